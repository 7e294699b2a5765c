#pragma once
// Writes a stress scenario (sim/scenario.h) to disk, scored by the same code path as
// the real logs:
//  - CARMEN: <folder>/<name>-<seed>.clf (FLASER or ROBOTLASER1 + ODOM + PARAM lines) and
//    <folder>/<name>-<seed>.relations beside it, so `pfslam run <log>` finds and scores
//    against the relations (relations_sampler.h);
//  - ECE276A: the folder format of the demo (ece276a_writer.h) with the scenario's world,
//    path and laser geometry, motion from wheel encoders and a gyro (the encoders slip,
//    the gyro carries the scenario's heading scale error), the LiDAR at the ECE276A
//    mount, and ground truth (scored by ATE, as the demo).
#include <filesystem>
#include <string>

#include "data/dataset.h"
#include "sim/relations_sampler.h"
#include "sim/scenario.h"

namespace pfslam::sim {

enum class ScenarioFormat { Carmen, Ece276a };

// "carmen" / "ece276a"; throws ConfigError naming the choices otherwise.
ScenarioFormat parseScenarioFormat(const std::string& text);

struct ScenarioFiles {
  std::filesystem::path log;        // the .clf file, or the ECE276A folder
  std::filesystem::path relations;  // CARMEN only
  SampledRelations sampled;         // CARMEN only
};

// The relations of a scenario run (its scans' true poses, default sampling).
SampledRelations scenarioRelations(const ScenarioRun& run);

// The ECE276A-format dataset of a scenario run (see above).
Dataset ece276aFlavour(const ScenarioRun& run);

// Writes `run` into `folder` (created when missing).
ScenarioFiles writeScenario(const ScenarioRun& run, const std::filesystem::path& folder,
                            ScenarioFormat format);

// makeScenarioRun + writeScenario in CARMEN format: the log path to give `pfslam run`.
std::filesystem::path writeScenarioLog(const std::string& name, std::uint64_t seed,
                                       const std::filesystem::path& folder);

}  // namespace pfslam::sim
