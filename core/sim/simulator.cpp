#include "sim/simulator.h"

#include <cmath>
#include <string>

#include "common/error.h"
#include "sim/sim_robot.h"

namespace pfslam::sim {
namespace {

// Offsets (seconds) of each stream's first stamp, so that streams do not tie.
constexpr double kEncoderOffset = 0.0;
constexpr double kImuOffset = 0.003;
constexpr double kLidarOffset = 0.011;
constexpr double kRgbdOffset = 0.05;
constexpr double kRgbLag = 0.012;  // RGB stamp after its disparity stamp

std::vector<TimedPose> truePoses(const SimPath& path, double start, double rate) {
  std::vector<TimedPose> poses;
  const auto n = static_cast<std::size_t>(std::floor(path.duration() * rate)) + 1;
  poses.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / rate;
    poses.push_back({start + t, path.pose(t)});
  }
  return poses;
}

}  // namespace

Simulation::Simulation(const SimOptions& options)
    : options_(options),
      world_(SimWorld::generate(options.seed, options.world)),
      path_(SimPath::drive(world_.layout().route, options.path)),
      robot_(makeSimRobotModel()) {}

RgbdImages Simulation::renderFrame(std::size_t index, double t) const {
  return renderRgbd(world_, robot_, path_.pose(t - options_.startTime), options_.sensors,
                    options_.seed, index);
}

Dataset Simulation::dataset(const ProgressFn& progress, std::stop_token stop) const {
  const SensorOptions& s = options_.sensors;
  const double t0 = options_.startTime, t1 = t0 + path_.duration();
  const std::uint64_t seed = options_.seed;
  Dataset d;
  d.name = "sim-" + std::to_string(seed);
  d.format = "sim";
  d.sourcePath = "sim:seed=" + std::to_string(seed);
  d.robot = robot_;
  d.wheelTicks = simulateWheels(
      path_, sensorTimes(t0, t1, s.encoderRate, kEncoderOffset, s.jitter, seed, 1), t0, s, seed);
  d.imu = simulateImu(path_, sensorTimes(t0, t1, s.imuRate, kImuOffset, s.jitter, seed, 2), t0, s,
                      seed);
  d.scans =
      simulateScans(world_, path_, robot_,
                    sensorTimes(t0, t1, s.lidarRate, kLidarOffset, s.jitter, seed, 3), t0, s, seed);
  const std::vector<double> frameTimes =
      s.rgbdRate > 0.0 ? sensorTimes(t0, t1 - kRgbLag, s.rgbdRate, kRgbdOffset, s.jitter, seed, 4)
                       : std::vector<double>{};
  d.rgbd.resize(frameTimes.size());
  for (std::size_t k = 0; k < frameTimes.size(); ++k) {
    if (!reportProgress(progress, stop, k, frameTimes.size())) throw Cancelled();
    RgbdFrame& f = d.rgbd[k];
    f.t = frameTimes[k];
    f.rgbTime = frameTimes[k] + kRgbLag;
    if (options_.renderImages) {
      RgbdImages images = renderFrame(k, f.t);
      f.disparity = std::move(images.disparity);
      f.rgb = std::move(images.rgb);
    }
  }
  GroundTruth gt = world_.groundTruth(options_.groundTruthResolution);
  gt.poses = truePoses(path_, t0, options_.groundTruthRate);
  d.groundTruth = std::move(gt);
  const Layout& layout = world_.layout();
  d.metadata["sim.seed"] = std::to_string(seed);
  d.metadata["sim.world_m"] =
      std::to_string(layout.extent.width()) + " x " + std::to_string(layout.extent.height());
  d.metadata["sim.rooms"] = std::to_string(layout.roomCount);
  d.metadata["sim.loops"] = std::to_string(layout.loopCount);
  d.metadata["sim.path_length_m"] = std::to_string(path_.length());
  d.metadata["sim.duration_s"] = std::to_string(path_.duration());
  d.metadata["laser.fov_deg"] = std::to_string(s.lidarFovDeg);
  reportProgress(progress, stop, frameTimes.size(), frameTimes.size());
  return d;
}

Dataset simulate(const SimOptions& options, const ProgressFn& progress, std::stop_token stop) {
  return Simulation(options).dataset(progress, stop);
}

}  // namespace pfslam::sim
