#pragma once
// Planar laser scanners of CARMEN robots (SICK LMS and alike), simulated against the
// world: beam geometry as the CARMEN loader reads it back (FLASER: 180° from −90°,
// n even → 180°/n, n odd → 180°/(n−1); ROBOTLASER1: start angle and field of view in
// the line), Gaussian range noise, ranges quantised to the scanner's resolution (1 cm),
// dropouts reported as 0 m (no measurement, below the loader's minimum range) and beams
// without a return within the scanner's range reported as `noReturn` (SICK: 81.91 m,
// at or beyond the 80 m maximum), as do a few beams at random (no echo from a dark or
// specular surface). The scanner sits at `mount` in the body frame.
#include <cstdint>
#include <vector>

#include "data/records.h"
#include "geometry/pose2.h"
#include "sim/sim_path.h"
#include "sim/sim_world.h"

namespace pfslam::sim {

struct LaserConfig {
  int beams = 180;
  bool robotLaser = false;     // written as ROBOTLASER1 (else FLASER)
  double startAngle = 0.0;     // rad, first beam (ROBOTLASER1 start_angle)
  double fov = 0.0;            // rad, first to last beam (ROBOTLASER1 fov)
  double rangeMax = 80.0;      // metres: farther surfaces give no return
  float noReturn = 81.91F;     // metres reported for a beam without a return
  double rangeNoise = 0.01;    // metres, std
  double resolution = 0.01;    // metres, range quantum
  double dropoutRate = 0.005;  // probability a beam reports 0 m
  double noReturnRate = 0.01;  // probability a beam gets no echo (dark or glass surface)
  double rate = 5.0;           // Hz
  Pose2 mount;                 // laser pose in the body frame (m, rad)
};

// FLASER geometry for n beams (the loader's convention): start −90°, increment
// 180°/n (n even) or 180°/(n − 1) (n odd).
LaserConfig flaserConfig(int beams);
// ROBOTLASER1 geometry: n beams from startDeg over fovDeg (first to last beam).
LaserConfig robotLaserConfig(int beams, double startDeg, double fovDeg);

// The Scan fields (angles, range limits) exactly as the CARMEN loader makes them for
// this configuration, without ranges.
Scan scanGeometry(const LaserConfig& config);

// Scans at dataset times `times` (path time = t − startTime), each with its own noise
// stream; odometry poses are left for the caller to attach.
std::vector<Scan> simulateLaser(const SimWorld& world, const SimPath& path,
                                const LaserConfig& config, const std::vector<double>& times,
                                double startTime, std::uint64_t seed);

}  // namespace pfslam::sim
