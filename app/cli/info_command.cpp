// `pfslam info PATH [--json]`: loads a dataset (file, folder or demo[:SEED]) and prints
// its summary (core/io/dataset_summary.h). Bad input → DataError → exit 2 (runCli).
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "datasets/open_dataset.h"
#include "io/dataset_summary.h"

namespace pfslam::cli {
namespace {

struct InfoArgs {
  std::string path;
  bool json = false;
  LoadOptions load;
  double maxRange = 0.0;
  double fovDeg = 0.0;
};

void runInfo(const InfoArgs& a, int& exitCode) {
  LoadOptions o = a.load;
  if (a.maxRange > 0.0) o.maxRange = a.maxRange;
  if (a.fovDeg > 0.0) o.flaserFovDeg = a.fovDeg;
  const DatasetSummary s = summarizeDataset(openDataset(a.path, o));
  if (a.json) {
    std::cout << summaryJson(s).dump(2) << '\n';
  } else {
    std::cout << summaryText(s);
  }
  exitCode = 0;
}

}  // namespace

void registerInfoCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd =
      app.add_subcommand("info", "Summarise a dataset: streams, rates, LiDAR, calibration");
  cmd->add_option("path", args->path, "dataset file or folder, or demo[:SEED]")->required();
  cmd->add_flag("--json", args->json, "print JSON instead of text");
  cmd->add_option("--max-range", args->maxRange, "LiDAR max range override (m)");
  cmd->add_option("--fov", args->fovDeg, "CARMEN FLASER field of view override (deg)");
  cmd->add_option("--decimate", args->load.beamDecimation, "keep every k-th beam");
  cmd->add_option("--begin", args->load.timeBegin, "start, seconds after the first record");
  cmd->add_option("--end", args->load.timeEnd, "end, seconds after the first record");
  cmd->callback([args, &exitCode] { runInfo(*args, exitCode); });
}

}  // namespace pfslam::cli
