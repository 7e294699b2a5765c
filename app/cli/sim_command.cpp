// `pfslam sim --out DIR [--seed S] [--duration s] [--rgbd-rate Hz] [--number N]`:
// simulates a run of the ECE276A robot through a generated indoor world (core/sim) and
// writes it in the ECE276A folder format with its ground truth. The defaults are the
// demo's (demo:SEED), so `pfslam sim --seed S` writes what openDataset("demo:S") holds.
// `pfslam sim --scenario NAME [--seed S] [--format carmen|ece276a] --out DIR` writes a
// stress scenario (sim/scenario.h): by default DIR/NAME-S.clf + DIR/NAME-S.relations.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "common/error.h"
#include "sim/demo_dataset.h"
#include "sim/ece276a_writer.h"
#include "sim/scenario_export.h"
#include "sim/simulator.h"

namespace pfslam::cli {
namespace {

struct SimArgs {
  std::string out;
  std::uint64_t seed = 1;
  std::optional<double> duration;
  std::optional<double> rgbdRate;
  int number = 20;
  bool quiet = false;
  std::string scenario;  // empty: the demo run
  std::string format;    // empty: ece276a for the demo, carmen for a scenario
};

sim::SimOptions simOptions(const SimArgs& a) {
  sim::SimOptions o = sim::demoOptions(a.seed);
  if (a.duration) {
    if (!(*a.duration > 0.0))
      throw ConfigError("--duration: expected a positive number of seconds");
    o.path.duration = *a.duration;
  }
  if (a.rgbdRate) {
    if (!(*a.rgbdRate >= 0.0 && *a.rgbdRate <= 30.0)) {
      throw ConfigError("--rgbd-rate: expected a rate from 0 to 30 Hz");
    }
    o.sensors.rgbdRate = *a.rgbdRate;
  }
  o.renderImages = false;  // rendered frame by frame while writing
  return o;
}

int runScenario(const SimArgs& a) {
  sim::checkScenarioName(a.scenario);  // before any work: lists the known names
  if (a.duration || a.rgbdRate) {
    throw ConfigError("--duration and --rgbd-rate apply to the demo run, not to --scenario");
  }
  const auto format = sim::parseScenarioFormat(a.format.empty() ? "carmen" : a.format);
  const sim::ScenarioRun run = sim::makeScenarioRun(a.scenario, a.seed);
  const sim::ScenarioFiles files = sim::writeScenario(run, a.out, format);
  if (!a.quiet) {
    const char* laser = format == sim::ScenarioFormat::Ece276a ? "Hokuyo npz"
                        : run.laser.robotLaser                 ? "ROBOTLASER1"
                                                               : "FLASER";
    std::cout << "wrote " << files.log.string() << ": " << run.dataset.scans.size() << " scans ("
              << run.laser.beams << " beams, " << laser << "), " << run.path.duration() << " s, "
              << run.path.length() << " m path";
    if (!files.relations.empty()) {
      std::cout << "; " << files.relations.string() << ": " << files.sampled.sequential
                << " relations along the path, " << files.sampled.revisits << " between revisits";
    }
    std::cout << " (scenario " << a.scenario << ", seed " << a.seed << ")\n";
  }
  return 0;
}

int runSim(const SimArgs& a) {
  if (!a.scenario.empty()) return runScenario(a);
  if (!a.format.empty() && a.format != "ece276a") {
    throw ConfigError("--format " + a.format + ": the demo run is written as ece276a only; " +
                      "CARMEN logs are written for --scenario runs");
  }
  const sim::Simulation simulation(simOptions(a));
  const Dataset d = simulation.dataset();
  const auto progress = [&](std::size_t done, std::size_t total) {
    if (!a.quiet) std::fprintf(stderr, "\rwriting RGB-D frame %zu/%zu", done, total);
    if (!a.quiet && done == total) std::fputc('\n', stderr);
    return true;
  };
  sim::writeEce276aFolder(
      d, a.out, {a.number},
      [&](std::size_t index, double t) { return simulation.renderFrame(index, t); }, progress);
  if (!a.quiet) {
    std::cout << "wrote " << a.out << ": " << d.wheelTicks.size() << " encoder readings, "
              << d.imu.size() << " IMU samples, " << d.scans.size() << " scans, " << d.rgbd.size()
              << " RGB-D frames, " << simulation.path().duration() << " s, "
              << simulation.path().length() << " m path (seed " << a.seed << ")\n";
  }
  return 0;
}

}  // namespace

void registerSimCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sim",
      "Simulate the ECE276A robot in a generated world (an ECE276A dataset folder), or a "
      "stress scenario (a CARMEN log + relations)");
  cmd->add_option("--out", args->out, "Output folder")->required();
  std::string names;
  for (const auto& n : sim::scenarioNames()) names += (names.empty() ? "" : ", ") + n;
  cmd->add_option("--scenario", args->scenario, "Stress scenario: " + names);
  cmd->add_option("--format", args->format,
                  "carmen (a scenario's default) or ece276a (the demo's, and the only one it has)");
  cmd->add_option("--seed", args->seed, "World, path and noise seed (default 1)");
  cmd->add_option(
      "--duration", args->duration,
      "Seconds of driving, at most 1200 (default: once round the route, about 2-3 min)");
  cmd->add_option("--rgbd-rate", args->rgbdRate, "Kinect frames per second (default 0.5)");
  cmd->add_option("--number", args->number, "Dataset number N in the file names (default 20)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", args->quiet, "No progress or summary output");
  cmd->callback([args, &exitCode] { exitCode = runSim(*args); });
}

}  // namespace pfslam::cli
