#include "sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.h"
#include "geometry/angle.h"
#include "sim/ring_layout.h"
#include "sim/sim_random.h"
#include "sim/sim_sensors.h"

namespace pfslam::sim {
namespace {

// Everything a scenario chooses before the sensors are sampled.
struct ScenarioPlan {
  Layout layout;
  WorldOptions world;
  SimPath path;
  std::vector<InPlaceTurn> turns;
  LaserConfig laser;
  OdometryErrors errors;
  // fast-turns: per-turn heading disagreement (rad) between odometry and truth over the
  // scan interval of the turn that turns most, drawn in [min, max].
  double turnErrorMin = 0.0, turnErrorMax = 0.0;
};

double signedUniform(SimRandom& rng, double lo, double hi) {
  return (rng.chance(0.5) ? 1.0 : -1.0) * rng.uniform(lo, hi);
}

OdometryErrors drawErrors(SimRandom& rng, double scale, double heading, double curvature) {
  OdometryErrors e;
  e.translationScale = signedUniform(rng, 0.5 * scale, scale);
  e.headingScale = signedUniform(rng, 0.5 * heading, heading);
  e.curvatureBias = signedUniform(rng, 0.5 * curvature, curvature);
  return e;
}

// A closed route driven with pure pursuit once round, then `overlap` metres further
// along the start of the route (the revisit).
SimPath driveRing(const std::vector<Eigen::Vector2d>& route, PathOptions o, double overlap) {
  o.duration = 0.0;
  const SimPath once = SimPath::drive(route, o);
  o.duration = once.duration() - o.standStill + overlap / o.cruiseSpeed;
  return SimPath::drive(route, o);
}

ScenarioPlan fastTurns(std::uint64_t seed) {
  ScenarioPlan p;
  p.layout = generateLayout(seed);
  SimRandom rng = makeStream(seed, SimStream::Trajectory, 0xF417);
  TurningPath tp = driveWithInPlaceTurns(p.layout.route, TurningPathOptions{}, rng);
  p.path = std::move(tp.path);
  p.turns = std::move(tp.turns);
  p.laser = flaserConfig(360);
  SimRandom err = makeStream(seed, SimStream::Wheels, 0xF417);
  p.errors = drawErrors(err, 0.02, 0.05, 3e-4);
  p.turnErrorMin = degToRad(12.0);
  p.turnErrorMax = degToRad(18.0);
  return p;
}

ScenarioPlan longCorridor(std::uint64_t seed) {
  ScenarioPlan p;
  SimRandom rng = makeStream(seed, SimStream::Layout, 0x10C0);
  RingLayoutOptions ring;
  ring.length = rng.uniform(60.0, 150.0);
  ring.depth = rng.uniform(8.0, 12.0);
  ring.corridorWidth = rng.uniform(1.8, 2.4);
  ring.minSpacing = 10.0;
  ring.maxSpacing = 20.0;
  p.layout = ringLayout(ring, rng);
  PathOptions o;
  o.cruiseSpeed = 0.8;
  o.maxLateralAccel = 0.3;
  o.cornerRadius = 1.0;
  o.lookahead = 0.8;
  p.path = driveRing(p.layout.route, o, 10.0);
  p.laser = robotLaserConfig(181, -90.0, 180.0);
  p.laser.mount = {0.08, 0.0, 0.0};
  SimRandom err = makeStream(seed, SimStream::Wheels, 0x10C0);
  p.errors = drawErrors(err, 0.03, 0.02, 4e-4);
  return p;
}

ScenarioPlan bigLoop(std::uint64_t seed) {
  ScenarioPlan p;
  SimRandom rng = makeStream(seed, SimStream::Layout, 0xB100);
  const double perimeter = rng.uniform(320.0, 560.0);
  RingLayoutOptions ring;
  ring.depth = rng.uniform(45.0, 70.0);
  ring.length = 0.5 * perimeter - ring.depth;
  ring.corridorWidth = rng.uniform(2.0, 3.0);
  ring.minSpacing = 3.0;
  ring.maxSpacing = 6.0;
  ring.pillars = true;
  p.layout = ringLayout(ring, rng);
  p.world.cellSize = 0.05;  // a 300 m building at 2.5 cm would take 1 GB of rasters
  PathOptions o;
  o.cruiseSpeed = 1.0;
  o.maxLateralAccel = 0.3;
  o.cornerRadius = 1.0;
  o.lookahead = 0.8;
  p.path = driveRing(p.layout.route, o, 20.0);
  p.laser = flaserConfig(180);
  SimRandom err = makeStream(seed, SimStream::Wheels, 0xB100);
  p.errors = drawErrors(err, 0.02, 0.02, 1.2e-3);
  return p;
}

// Seed k uses variant (k − 1) mod 5.
LaserConfig laserVariant(std::uint64_t seed) {
  LaserConfig c;
  switch ((seed + 4) % 5) {
    case 0:
      c = flaserConfig(180);
      c.mount = {0.05, 0.0, 0.0};
      break;
    case 1:
      c = robotLaserConfig(181, -90.0, 180.0);
      c.mount = {-0.05, 0.05, 0.0};
      break;
    case 2:
      c = flaserConfig(360);
      c.mount = {-0.05, 0.0, 0.0};
      break;
    case 3:
      c = robotLaserConfig(361, -90.0, 180.0);
      c.mount = {0.05, -0.05, 0.0};
      break;
    default:
      c = robotLaserConfig(360, -90.0, 179.5);
      c.mount = {-0.05, -0.05, 0.0};
      break;
  }
  return c;
}

ScenarioPlan laserVariants(std::uint64_t seed) {
  ScenarioPlan p;
  p.layout = generateLayout(seed);
  PathOptions o;
  o.cruiseSpeed = 0.5;
  p.path = SimPath::drive(p.layout.route, o);
  p.laser = laserVariant(seed);
  p.laser.noReturnRate = 0.03;
  SimRandom err = makeStream(seed, SimStream::Wheels, 0x1A5E);
  p.errors = drawErrors(err, 0.015, 0.03, 3e-4);
  return p;
}

ScenarioPlan planFor(const std::string& name, std::uint64_t seed) {
  if (name == "fast-turns") return fastTurns(seed);
  if (name == "long-corridor") return longCorridor(seed);
  if (name == "big-loop") return bigLoop(seed);
  return laserVariants(seed);
}

std::vector<double> stamps(double t0, double t1, double rate, double offset, std::uint64_t seed,
                           std::uint64_t stream) {
  std::vector<double> t = sensorTimes(t0, t1, rate, offset, 0.1 / rate, seed, stream);
  for (double& x : t) x = std::round(x * 1e6) / 1e6;
  return t;
}

// fast-turns: the slip of each turn so that, over the scan interval of the turn that
// turns most, odometry over-reports the rotation by the turn's drawn error.
std::vector<TurnSlip> turnSlips(const ScenarioPlan& p, const std::vector<double>& scanPathTimes,
                                std::uint64_t seed) {
  SimRandom rng = makeStream(seed, SimStream::Wheels, 0x511F);
  std::vector<TurnSlip> slips;
  for (const InPlaceTurn& turn : p.turns) {
    double most = 0.0;
    for (std::size_t k = 1; k < scanPathTimes.size(); ++k) {
      if (scanPathTimes[k] < turn.t0 || scanPathTimes[k - 1] > turn.t1) continue;
      most = std::max(most, std::abs(p.path.at(scanPathTimes[k]).heading -
                                     p.path.at(scanPathTimes[k - 1]).heading));
    }
    const double target = rng.uniform(p.turnErrorMin, p.turnErrorMax);
    if (most > 0.0) slips.push_back({turn.t0, turn.t1, target / most - p.errors.headingScale});
  }
  return slips;
}

RobotModel carmenRobot(const LaserConfig& laser) {
  RobotModel r;
  r.name = "carmen";
  r.motionSource = MotionSource::Odometry;
  r.lidarToBody = Eigen::Isometry3d::Identity();
  r.lidarToBody.translate(Eigen::Vector3d(laser.mount.x, laser.mount.y, 0.0));
  r.lidarToBody.rotate(Eigen::AngleAxisd(laser.mount.theta, Eigen::Vector3d::UnitZ()));
  return r;
}

}  // namespace

const std::vector<std::string>& scenarioNames() {
  static const std::vector<std::string> names{"fast-turns", "long-corridor", "big-loop",
                                              "laser-variants"};
  return names;
}

void checkScenarioName(const std::string& name) {
  const auto& known = scenarioNames();
  if (std::find(known.begin(), known.end(), name) != known.end()) return;
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  throw ConfigError("unknown scenario \"" + name + "\" (known: " + list + ")");
}

ScenarioRun makeScenarioRun(const std::string& name, std::uint64_t seed, bool withRanges) {
  checkScenarioName(name);
  ScenarioPlan plan = planFor(name, seed);
  ScenarioRun run{name,        seed,       SimWorld(std::move(plan.layout), plan.world),
                  plan.path,   plan.turns, plan.laser,
                  plan.errors, 20.0,       1000.0,
                  {},          {},         {}};
  const double t0 = run.startTime, t1 = t0 + run.path.duration();
  const std::vector<double> scanTimes = stamps(t0, t1, run.laser.rate, 0.011, seed, 3);
  const std::vector<double> odomTimes = stamps(t0, t1, run.odomRate, 0.0, seed, 1);
  std::vector<double> scanPathTimes;
  for (double t : scanTimes) scanPathTimes.push_back(t - t0);
  run.odometry =
      simulateOdometry(run.path, run.odometryErrors, turnSlips(plan, scanPathTimes, seed), seed);
  Dataset& d = run.dataset;
  d.name = name + "-" + std::to_string(seed);
  d.format = "carmen";
  d.sourcePath = "sim:" + name + ":" + std::to_string(seed);
  d.robot = carmenRobot(run.laser);
  if (withRanges) {
    d.scans = simulateLaser(run.world, run.path, run.laser, scanTimes, t0, seed);
  } else {
    d.scans.assign(scanTimes.size(), scanGeometry(run.laser));
    for (std::size_t k = 0; k < scanTimes.size(); ++k) d.scans[k].t = scanTimes[k];
  }
  for (Scan& s : d.scans) {
    s.odometry = odometryAt(run.odometry, s.t - t0);
    run.scanTruth.push_back({s.t, run.path.pose(s.t - t0)});
  }
  for (double t : odomTimes) {
    const PathState s = run.path.at(t - t0);
    d.odometry.push_back({t, odometryAt(run.odometry, t - t0),
                          s.v * (1.0 + run.odometryErrors.translationScale),
                          s.omega * (1.0 + run.odometryErrors.headingScale)});
  }
  GroundTruth gt = run.world.groundTruth(0.05);
  for (double t = 0.0; t <= run.path.duration(); t += 0.01) {
    gt.poses.push_back({t0 + t, run.path.pose(t)});
  }
  d.groundTruth = std::move(gt);
  d.metadata["sim.scenario"] = name;
  d.metadata["sim.seed"] = std::to_string(seed);
  d.metadata["sim.path_length_m"] = std::to_string(run.path.length());
  d.metadata["sim.duration_s"] = std::to_string(run.path.duration());
  d.metadata["laser.beams"] = std::to_string(run.laser.beams);
  d.metadata["laser.fov_deg"] = std::to_string(radToDeg(run.laser.fov));
  d.metadata["laser.type"] = run.laser.robotLaser ? "ROBOTLASER1" : "FLASER";
  return run;
}

Dataset makeScenarioDataset(const std::string& name, std::uint64_t seed) {
  return std::move(makeScenarioRun(name, seed).dataset);
}

}  // namespace pfslam::sim
