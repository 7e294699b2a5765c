#pragma once
// RunSettings: everything that determines an estimate — the SLAM options (a preset plus
// the panels' edits), the time range of the run and the engines compared. Changing any
// of it restarts the run.
#include <cstddef>
#include <limits>
#include <string>

#include "data/dataset.h"
#include "data/event_stream.h"
#include "slam/slam_options.h"

namespace pfslam {

struct RunSettings {
  SlamOptions slam;
  // Time range, seconds after the dataset's first time stamp (end = ∞: to the end).
  double timeBegin = 0.0;
  double timeEnd = std::numeric_limits<double>::infinity();
  // The engines run side by side over the same events (slam's engineNames()): the
  // primary one owns the main map (the right map side by side, the map of the overlay);
  // the comparison engine is the left map, or its trajectory over the primary map.
  // Empty comparison = the primary engine alone; the same name twice = alone too.
  std::string primaryEngine = "pf";
  std::string comparisonEngine = "dr";

  // The comparison engine actually run (empty when none or the same as the primary).
  std::string comparison() const {
    return comparisonEngine == primaryEngine ? std::string() : comparisonEngine;
  }

  // Scans of `dataset` inside the time range (the scan events the run steps through,
  // the same bounds as buildEventStream's).
  std::size_t scansInRange(const Dataset& dataset) const {
    const EventStreamOptions range = streamOptions(dataset);
    std::size_t n = 0;
    for (const Scan& scan : dataset.scans)
      n += scan.t >= range.startTime && scan.t <= range.endTime;
    return n;
  }

  // The event-stream options for `dataset` (absolute dataset clock).
  EventStreamOptions streamOptions(const Dataset& dataset) const {
    EventStreamOptions options;
    const double start = dataset.startTime();
    options.startTime = start + timeBegin;
    options.endTime = timeEnd == std::numeric_limits<double>::infinity() ? 1e300 : start + timeEnd;
    return options;
  }
};

}  // namespace pfslam
