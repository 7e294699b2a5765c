#pragma once
// Recorded runs drawn over a map (the Runs panel's A and B): one trajectory per engine
// of each run, in colours of their own — A in purples, B in teals, the run's primary
// engine dark and its compared engine light — so that they stand apart from the live
// run's red / blue / green.
#include <string>
#include <vector>

#include "geometry/pose2.h"
#include "scene/scene_options.h"

namespace pfslam {

struct RunOverlay {
  std::string label;  // legend text, e.g. "A: Particle filter, seed 1"
  Rgb colour{0.0, 0.0, 0.0};
  std::vector<TimedPose> poses;  // map frame, metres
};

// The colour of run A's (b = false) or B's engine `engineIndex` (0 = primary).
Rgb runOverlayColour(bool b, std::size_t engineIndex);

}  // namespace pfslam
