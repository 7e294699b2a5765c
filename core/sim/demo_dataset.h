#pragma once
// The built-in demo: a simulated run of the ECE276A robot (core/sim) that needs no
// files. openDataset("demo"), the GUI's start page and the SLAM tests use it.
#include <cstdint>

#include "data/dataset.h"
#include "sim/simulator.h"

namespace pfslam::sim {

// Options of the demo run for `seed`: the simulator's defaults, except RGB-D frames at
// 0.5 Hz (instead of the Kinect's 10 Hz) so that the images held in memory stay small
// (about 70 frames of 1.5 MB; consecutive frames still overlap on the floor).
SimOptions demoOptions(std::uint64_t seed = 1);

// The demo dataset (name "sim-demo", format "sim"), with ground truth. Deterministic:
// the same seed gives bit-identical records.
Dataset makeDemoDataset(std::uint64_t seed = 1);

}  // namespace pfslam::sim
