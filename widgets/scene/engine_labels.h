#pragma once
// Human-readable names of slam's engines for titles, legends and menus:
// "pf" → "Particle filter", "dr" → "Dead reckoning", "rbpf" → "Rao-Blackwellized PF";
// an unknown engine shows its short name.
#include <string>

namespace pfslam {

std::string engineLabel(const std::string& engine);

}  // namespace pfslam
