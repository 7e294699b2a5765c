#include "slam/engine_factory.h"

#include "common/error.h"
#include "slam/dead_reckoning_engine.h"
#include "slam/particle_slam_engine.h"

namespace pfslam {

std::unique_ptr<SlamEngine> makeEngine(const std::string& name, const SlamOptions& options) {
  if (name == "pf") return std::make_unique<ParticleSlamEngine>(options);
  if (name == "dr") return std::make_unique<DeadReckoningEngine>(options);
  throw ConfigError("engine " + name + ": expected one of pf, dr");
}

std::vector<std::string> engineNames() {
  return {"pf", "dr"};
}

}  // namespace pfslam
