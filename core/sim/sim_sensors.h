#pragma once
// Simulated proprioceptive and LiDAR sensors of the ECE276A robot, sampled from the
// true motion (SimPath) and the world (SimWorld). Every stream draws its noise from its
// own seeded SimRandom stream, so one seed gives bit-identical records.
//
// Error model (what makes dead reckoning drift while a particle filter can fix it):
//  - wheels: each of the 4 wheels' true rolling distance per tick differs from the
//    nominal 0.0022 m (tyre radius error, per side), plus per-reading slip noise
//    (relative, per wheel); ticks are integers (the loader's counts).
//  - gyro: a constant bias of random sign, a scale-factor error, white noise.
//  - LiDAR: Gaussian range noise, random dropouts reported as 0 m (< rangeMin,
//    invalid, as the Hokuyo reports error codes), beams with no return within
//    rangeMax also 0 m. A scan is taken at one instant (no motion distortion).
#include <cstdint>
#include <vector>

#include "data/records.h"
#include "data/robot_model.h"
#include "sim/sim_path.h"
#include "sim/sim_world.h"

namespace pfslam::sim {

struct SensorOptions {
  // Rates (Hz) and clock: the k-th stamp of a stream is startTime + offset + k/rate,
  // jittered uniformly by ±jitter seconds.
  double encoderRate = 40.0;
  double imuRate = 100.0;
  double lidarRate = 20.0;
  double rgbdRate = 10.0;
  double jitter = 0.001;
  // Wheels: true metres per tick = 0.0022 · scale (per side); slip noise (relative std
  // of each wheel's travel per reading).
  double wheelScaleLeft = 1.025;
  double wheelScaleRight = 1.035;
  double wheelSlip = 0.03;
  // Gyro yaw rate: |bias| drawn in [biasMin, biasMax] rad/s with a random sign;
  // measured = (1 + scale)·true + bias + N(0, noise²).
  double gyroBiasMin = 0.0010;
  double gyroBiasMax = 0.0018;
  double gyroScale = 0.01;
  double gyroNoise = 0.01;
  double accelNoise = 0.05;  // m/s²
  // LiDAR (Hokuyo UTM-30LX): 1081 beams over −135°…135°, 0.1–30 m.
  int lidarBeams = 1081;
  double lidarFovDeg = 270.0;
  double rangeMin = 0.1;
  double rangeMax = 30.0;
  double rangeNoise = 0.01;   // metres, std
  double dropoutRate = 0.02;  // probability a beam returns nothing
  // Kinect: disparity noise (std, disparity units) and the depth range it measures.
  double disparityNoise = 0.3;
  double minDepth = 0.45;  // metres
  double maxDepth = 8.0;   // metres
};

// Stamps of a stream at `rate` Hz over [start, end], jittered (strictly increasing).
std::vector<double> sensorTimes(double start, double end, double rate, double offset, double jitter,
                                std::uint64_t seed, std::uint64_t stream);

// Encoder readings at `times` (dataset clock = path time + startTime). Returns per-side
// ticks as the ECE276A loader makes them: left = (FL + RL)/2, right = (FR + RR)/2
// counts since the previous reading (the first reading counts from the start).
std::vector<WheelTicks> simulateWheels(const SimPath& path, const std::vector<double>& times,
                                       double startTime, const SensorOptions& o,
                                       std::uint64_t seed);

// IMU samples: yaw rate (z) with bias, scale error and noise; x/y rates noise only;
// linear acceleration (m/s²) = (dv/dt, v·ω, 9.80665) + noise.
std::vector<ImuSample> simulateImu(const SimPath& path, const std::vector<double>& times,
                                   double startTime, const SensorOptions& o, std::uint64_t seed);

// The ideal (noise-free) range of each beam from the LiDAR at `lidarPose` (world frame):
// the distance to the first solid cell, or +inf when none lies within rangeMax.
std::vector<double> idealRanges(const SimWorld& world, const Pose2& lidarPose,
                                const SensorOptions& o);

// LiDAR scans at `times`, in parallel over scans (each scan has its own noise stream).
std::vector<Scan> simulateScans(const SimWorld& world, const SimPath& path, const RobotModel& robot,
                                const std::vector<double>& times, double startTime,
                                const SensorOptions& o, std::uint64_t seed);

}  // namespace pfslam::sim
