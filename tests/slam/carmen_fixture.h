#pragma once
// End-to-end runs on a CARMEN log with the carmen preset, scored by the relations metric
// (Kümmerle et al. 2009), shared by the end-to-end tests of the pf and rbpf engines.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "datasets/open_dataset.h"
#include "eval/relations.h"
#include "session_fixture.h"
#include "slam/engine_factory.h"
#include "slam/run_session.h"

namespace pfslam::test {

struct CarmenRun {
  DatasetPtr dataset;
  std::unique_ptr<RunSession> session;    // finished; engine i is engines[i]
  std::vector<RelationsError> relations;  // per engine, relations inside the run's span
  std::size_t poses(std::size_t i) const {
    return session->engine(i).snapshot()->trajectory.size();
  }
};

// Runs `engines` (makeEngine names) side by side with the carmen preset over the first
// `scans` scans of `log` (0 = all) and scores each trajectory against `relationsFile`.
// `seed` replaces the preset's filter seed when given; `edit`, when given, changes the
// preset's options before the run. Throws on a load or configuration error; an
// unfinished run leaves `relations` empty.
inline CarmenRun runCarmenLog(const std::filesystem::path& log,
                              const std::filesystem::path& relationsFile, std::size_t scans,
                              const std::vector<std::string>& engines,
                              std::optional<std::uint64_t> seed = std::nullopt,
                              const std::function<void(SlamOptions&)>& edit = {}) {
  CarmenRun run;
  run.dataset = std::make_shared<const Dataset>(openDataset(log.string()));
  EventStreamOptions span;
  if (scans > 0 && scans <= run.dataset->scans.size())
    span.endTime = run.dataset->scans[scans - 1].t;
  SlamOptions options = loadSlamOptions(findPreset("carmen"));
  if (seed) options.seed = *seed;
  if (edit) edit(options);
  run.session = runEngines(run.dataset, options, engines, span);
  if (!run.session->finished()) return run;
  const auto relations = readRelations(relationsFile);
  for (std::size_t i = 0; i < engines.size(); ++i)
    run.relations.push_back(
        evaluateRelations(run.session->engine(i).snapshot()->trajectory, relations));
  return run;
}

}  // namespace pfslam::test
