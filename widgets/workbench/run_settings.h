#pragma once
// RunSettings: everything that determines an estimate — the SLAM options (a preset plus
// the panels' edits) and the time range of the run. Changing any of it restarts the run.
#include <limits>

#include "data/dataset.h"
#include "data/event_stream.h"
#include "slam/slam_options.h"

namespace pfslam {

struct RunSettings {
  SlamOptions slam;
  // Time range, seconds after the dataset's first time stamp (end = ∞: to the end).
  double timeBegin = 0.0;
  double timeEnd = std::numeric_limits<double>::infinity();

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
