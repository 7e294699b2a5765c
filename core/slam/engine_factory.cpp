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

}  // namespace pfslam
