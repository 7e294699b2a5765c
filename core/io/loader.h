#pragma once
// The dataset loader interface (DESIGN.md, Loaders): a loader says how well it can read
// a path (content sniffing + extension) and turns it into a fully calibrated Dataset.
#include <limits>
#include <optional>
#include <stop_token>
#include <string>

#include "common/progress.h"
#include "data/dataset.h"

namespace pfslam {

// Options that apply to every loader (each loader documents which it honours).
struct LoadOptions {
  // LiDAR maximum range override (metres): ranges at or beyond it mean "no return".
  std::optional<double> maxRange;
  // Field of view override (degrees) for CARMEN FLASER lines, which carry none
  // (default 180°, first beam at −fov/2).
  std::optional<double> flaserFovDeg;
  // Keep every k-th beam of each scan (1 = all); the angle increment grows k-fold.
  int beamDecimation = 1;
  // Time range on the dataset clock, in seconds RELATIVE to the first time stamp of
  // the loaded dataset: records outside [timeBegin, timeEnd] are dropped.
  double timeBegin = 0.0;
  double timeEnd = std::numeric_limits<double>::infinity();
};

class Loader {
 public:
  virtual ~Loader() = default;
  // Short format name, stored as Dataset::format ("carmen", "ece276a", "thor", "kaist").
  virtual std::string name() const = 0;
  // 0 = cannot read; higher = more confident (extension ~10, content signature ~50+).
  // Never throws: unreadable paths score 0.
  virtual int canRead(const std::string& path) const = 0;
  // Loads the dataset. Throws DataError naming the file, line or array on bad input,
  // Cancelled when `stop` is requested or `progress` returns false.
  virtual Dataset load(const std::string& path, const LoadOptions& options,
                       const ProgressFn& progress, std::stop_token stop) const = 0;
};

}  // namespace pfslam
