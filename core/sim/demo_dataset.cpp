#include "sim/demo_dataset.h"

namespace pfslam::sim {

SimOptions demoOptions(std::uint64_t seed) {
  SimOptions o;
  o.seed = seed;
  o.sensors.rgbdRate = 0.5;
  return o;
}

Dataset makeDemoDataset(std::uint64_t seed) {
  Dataset d = simulate(demoOptions(seed));
  d.name = "sim-demo";
  return d;
}

}  // namespace pfslam::sim
