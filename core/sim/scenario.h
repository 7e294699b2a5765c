#pragma once
// Stress scenarios (issue 12): simulated CARMEN-style runs (odometry poses + a SICK-like
// laser) that stress what the tuned logs do not. Each scenario is a function of its
// seed; core/sim/README.md lists what each stresses and its numbers.
//   fast-turns     in-place turns of 90–180°/s; wheel slip and a heading scale error
//                  make odometry increments between two scans differ from the truth by
//                  10–20° during the turns; 360 × 0.5° FLASER.
//   long-corridor  a corridor loop whose long sides are 60–150 m with a door or alcove
//                  only every 10–20 m; ROBOTLASER1, 181 beams.
//   big-loop       a 300–600 m corridor loop, revisited after ≥ 3 m of odometry drift;
//                  180 × 1° FLASER.
//   laser-variants the demo world with the laser varied by seed: 180 × 1°, 181, 360 ×
//                  0.5°, 361 beams, 80 m SICK with no-return values (81.91 m), mounted
//                  ±5 cm off the robot centre.
#include <cstdint>
#include <string>
#include <vector>

#include "data/dataset.h"
#include "sim/laser_model.h"
#include "sim/odometry_model.h"
#include "sim/sim_path.h"
#include "sim/sim_world.h"
#include "sim/turning_path.h"

namespace pfslam::sim {

// The names, in the order the CLI lists them.
const std::vector<std::string>& scenarioNames();
// Throws ConfigError "unknown scenario \"x\" (known: fast-turns, ...)" for other names.
void checkScenarioName(const std::string& name);

struct ScenarioRun {
  std::string name;
  std::uint64_t seed = 1;
  SimWorld world;
  SimPath path;
  std::vector<InPlaceTurn> turns;  // fast-turns only
  LaserConfig laser;
  OdometryErrors odometryErrors;
  double odomRate = 20.0;           // Hz of the ODOM records
  double startTime = 1000.0;        // dataset clock at path time 0, seconds
  std::vector<TimedPose> odometry;  // simulated odometry at 100 Hz, path time
  // The dataset: scans (each with its odometry pose), ODOM records, robot model with the
  // laser mount, ground truth (true poses at 100 Hz and at every scan, occupancy).
  // Format "carmen", name "<name>-<seed>", source "sim:<name>:<seed>". Time stamps are
  // whole microseconds so that they survive the CARMEN text format exactly.
  Dataset dataset;
  std::vector<TimedPose> scanTruth;  // true body pose at every scan time (dataset clock)
};

// Generates scenario `name` for `seed` (deterministic). Throws ConfigError for an
// unknown name (listing the known ones). Without `withRanges` the scans carry their
// time, geometry and odometry but no ranges (the laser is not ray cast: for checks of
// the world, path and odometry only).
ScenarioRun makeScenarioRun(const std::string& name, std::uint64_t seed, bool withRanges = true);

// The dataset alone (what `pfslam sim --scenario NAME --seed S --format carmen` writes and
// the CARMEN loader reads back), e.g. for sweeps over "sim:NAME:SEED" datasets.
Dataset makeScenarioDataset(const std::string& name, std::uint64_t seed);

}  // namespace pfslam::sim
