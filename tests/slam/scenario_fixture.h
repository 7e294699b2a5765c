#pragma once
// End-to-end runs on a stress scenario (core/sim/README.md) written as a CARMEN log with
// its relations file and read back as `pfslam run` reads it (carmen_fixture.h).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "carmen_fixture.h"
#include "sim/scenario_export.h"
#include "support/temp_dir.h"

namespace pfslam::test {

// Scenario `name`, world seed `world`, run by `engines` with the carmen preset (changed by
// `edit` when given) at filter seed `filterSeed` and scored against the scenario's
// relations. The log lives in a temporary folder only while it is read.
inline CarmenRun runScenarioLog(const std::string& name, std::uint64_t world,
                                const std::vector<std::string>& engines, std::uint64_t filterSeed,
                                const std::function<void(SlamOptions&)>& edit = {}) {
  const TempDir dir;
  const std::filesystem::path log = sim::writeScenarioLog(name, world, dir.path());
  auto relations = log;
  relations.replace_extension(".relations");
  return runCarmenLog(log, relations, 0, engines, filterSeed, edit);
}

}  // namespace pfslam::test
