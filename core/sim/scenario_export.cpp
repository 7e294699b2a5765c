#include "sim/scenario_export.h"

#include "common/error.h"
#include "sim/carmen_writer.h"
#include "sim/ece276a_writer.h"
#include "sim/sim_robot.h"
#include "sim/sim_sensors.h"

namespace pfslam::sim {

ScenarioFormat parseScenarioFormat(const std::string& text) {
  if (text == "carmen") return ScenarioFormat::Carmen;
  if (text == "ece276a") return ScenarioFormat::Ece276a;
  throw ConfigError("--format " + text + ": expected carmen or ece276a");
}

SampledRelations scenarioRelations(const ScenarioRun& run) {
  return sampleRelations(run.scanTruth);
}

Dataset ece276aFlavour(const ScenarioRun& run) {
  const double t0 = run.startTime, t1 = t0 + run.path.duration();
  SensorOptions s;
  s.gyroScale = run.odometryErrors.headingScale;
  s.wheelScaleLeft = 1.0 + run.odometryErrors.translationScale;
  s.wheelScaleRight = 1.0 + run.odometryErrors.translationScale;
  const std::uint64_t seed = run.seed;
  Dataset d;
  d.name = run.dataset.name;
  d.format = "sim";
  d.sourcePath = run.dataset.sourcePath;
  d.robot = makeSimRobotModel();
  d.wheelTicks = simulateWheels(
      run.path, sensorTimes(t0, t1, s.encoderRate, 0.0, s.jitter, seed, 1), t0, s, seed);
  d.imu =
      simulateImu(run.path, sensorTimes(t0, t1, s.imuRate, 0.003, s.jitter, seed, 2), t0, s, seed);
  LaserConfig laser = run.laser;
  laser.mount = d.robot.lidarPose2();
  std::vector<double> times;
  for (const Scan& scan : run.dataset.scans) times.push_back(scan.t);
  d.scans = simulateLaser(run.world, run.path, laser, times, t0, seed);
  d.groundTruth = run.dataset.groundTruth;
  d.metadata = run.dataset.metadata;
  return d;
}

ScenarioFiles writeScenario(const ScenarioRun& run, const std::filesystem::path& folder,
                            ScenarioFormat format) {
  ScenarioFiles files;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw Error("cannot create the folder '" + folder.string() + "': " + ec.message());
  if (format == ScenarioFormat::Ece276a) {
    const Dataset d = ece276aFlavour(run);
    writeEce276aFolder(d, folder, {});
    files.log = folder;
    return files;
  }
  const std::string stem = run.name + "-" + std::to_string(run.seed);
  files.log = folder / (stem + ".clf");
  files.relations = folder / (stem + ".relations");
  writeCarmenLog(run.dataset, files.log, {run.laser.robotLaser});
  files.sampled = scenarioRelations(run);
  writeRelations(files.relations, files.sampled.relations);
  return files;
}

std::filesystem::path writeScenarioLog(const std::string& name, std::uint64_t seed,
                                       const std::filesystem::path& folder) {
  return writeScenario(makeScenarioRun(name, seed), folder, ScenarioFormat::Carmen).log;
}

}  // namespace pfslam::sim
