#pragma once
// A short simulated run (core/sim) without rendered images, shared by the engine tests.
#include <memory>

#include "sim/demo_dataset.h"
#include "sim/simulator.h"

namespace pfslam::test {

// The demo world and robot, `seconds` of driving, no RGB-D frames.
inline std::shared_ptr<const Dataset> shortSimRun(double seconds, std::uint64_t seed = 1) {
  sim::SimOptions o = sim::demoOptions(seed);
  o.path.duration = seconds;
  o.renderImages = false;
  Dataset d = sim::simulate(o);
  d.rgbd.clear();  // frames without rendered images: nothing to texture
  return std::make_shared<const Dataset>(std::move(d));
}

}  // namespace pfslam::test
