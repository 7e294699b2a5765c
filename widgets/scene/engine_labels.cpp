#include "scene/engine_labels.h"

namespace pfslam {

std::string engineLabel(const std::string& engine) {
  if (engine == "pf") return "Particle filter";
  if (engine == "dr") return "Dead reckoning";
  if (engine == "rbpf") return "Rao-Blackwellized PF";
  return engine;
}

}  // namespace pfslam
