#pragma once
// Simulation: a seeded synthetic run of the ECE276A robot through a generated indoor
// world, with ground truth. Building the Simulation generates the world and the true
// path; dataset() samples every sensor from them.
#include <cstdint>
#include <stop_token>

#include "common/progress.h"
#include "data/dataset.h"
#include "sim/rgbd_renderer.h"
#include "sim/sim_path.h"
#include "sim/sim_sensors.h"
#include "sim/sim_world.h"

namespace pfslam::sim {

struct SimOptions {
  std::uint64_t seed = 1;
  WorldOptions world;
  PathOptions path;
  SensorOptions sensors;
  double startTime = 0.0;               // dataset clock of the path's t = 0, seconds
  double groundTruthResolution = 0.05;  // metres per ground-truth raster cell
  double groundTruthRate = 100.0;       // Hz of the ground-truth poses
  // Render the RGB-D images into the dataset (else frames carry only time stamps and
  // renderFrame() renders them on demand, e.g. while writing them to disk).
  bool renderImages = true;
};

class Simulation {
 public:
  explicit Simulation(const SimOptions& options);

  const SimOptions& options() const { return options_; }
  const SimWorld& world() const { return world_; }
  const SimPath& path() const { return path_; }
  const RobotModel& robot() const { return robot_; }

  // All streams and ground truth (name "sim-<seed>", format "sim"). Progress counts
  // RGB-D frames rendered; throws Cancelled when asked to stop.
  Dataset dataset(const ProgressFn& progress = {}, std::stop_token stop = {}) const;
  // The images of RGB-D frame `index` taken at dataset time `t`.
  RgbdImages renderFrame(std::size_t index, double t) const;

 private:
  SimOptions options_;
  SimWorld world_;
  SimPath path_;
  RobotModel robot_;
};

// Shorthand: Simulation(options).dataset().
Dataset simulate(const SimOptions& options, const ProgressFn& progress = {},
                 std::stop_token stop = {});

}  // namespace pfslam::sim
