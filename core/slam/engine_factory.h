#pragma once
// makeEngine: the engines by their short names (Cartographer style: options + factory).
#include <memory>
#include <string>
#include <vector>

#include "slam/slam_engine.h"
#include "slam/slam_options.h"

namespace pfslam {

// "pf" → ParticleSlamEngine, "dr" → DeadReckoningEngine, "rbpf" → RbpfEngine. Throws
// ConfigError otherwise.
std::unique_ptr<SlamEngine> makeEngine(const std::string& name, const SlamOptions& options);
// The names makeEngine() accepts.
std::vector<std::string> engineNames();

}  // namespace pfslam
