#pragma once
// makeEngine: the engines by their short names (Cartographer style: options + factory).
#include <memory>
#include <string>
#include <vector>

#include "data/dataset.h"
#include "slam/slam_engine.h"
#include "slam/slam_options.h"

namespace pfslam {

// "pf" → ParticleSlamEngine, "dr" → DeadReckoningEngine, "rbpf" → RbpfEngine. Throws
// ConfigError otherwise.
std::unique_ptr<SlamEngine> makeEngine(const std::string& name, const SlamOptions& options);
// The names makeEngine() accepts.
std::vector<std::string> engineNames();

// Why engine `name` cannot run on `dataset` ("no LiDAR stream in this dataset" for the
// particle filters on a dataset without scans), or empty when it can. Dead reckoning
// runs on any dataset with motion (wheels + gyro, or odometry).
std::string engineUnavailableReason(const std::string& name, const Dataset& dataset);

// `names` without the engines that cannot run on `dataset`; each one left out is
// appended to `skipped` as "<name>: <reason>".
std::vector<std::string> runnableEngines(const std::vector<std::string>& names,
                                         const Dataset& dataset, std::vector<std::string>& skipped);

}  // namespace pfslam
