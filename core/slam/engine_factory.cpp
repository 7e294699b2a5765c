#include "slam/engine_factory.h"

#include "common/error.h"
#include "slam/dead_reckoning_engine.h"
#include "slam/particle_slam_engine.h"
#include "slam/rbpf_engine.h"

namespace pfslam {

std::unique_ptr<SlamEngine> makeEngine(const std::string& name, const SlamOptions& options) {
  if (name == "pf") return std::make_unique<ParticleSlamEngine>(options);
  if (name == "dr") return std::make_unique<DeadReckoningEngine>(options);
  if (name == "rbpf") return std::make_unique<RbpfEngine>(options);
  throw ConfigError("engine " + name + ": expected one of pf, dr, rbpf");
}

std::vector<std::string> engineNames() {
  return {"pf", "dr", "rbpf"};
}

std::string engineUnavailableReason(const std::string& name, const Dataset& dataset) {
  if (name.empty() || name == "dr") return {};
  if (dataset.scans.empty()) return "no LiDAR stream in this dataset";
  return {};
}

std::vector<std::string> runnableEngines(const std::vector<std::string>& names,
                                         const Dataset& dataset,
                                         std::vector<std::string>& skipped) {
  std::vector<std::string> runnable;
  for (const std::string& name : names) {
    const std::string reason = engineUnavailableReason(name, dataset);
    if (reason.empty())
      runnable.push_back(name);
    else
      skipped.push_back(name + ": " + reason);
  }
  return runnable;
}

}  // namespace pfslam
