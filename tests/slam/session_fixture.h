#pragma once
// Engines run side by side over a dataset (RunSession), shared by the engine and
// end-to-end tests of tests/slam.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <tbb/global_control.h>

#include "slam/engine_factory.h"
#include "slam/run_session.h"

namespace pfslam::test {

// Runs the engines named `engines` (makeEngine names, in that order) with `options` over
// `span` of `dataset` to the end; check finished() for a complete run.
inline std::unique_ptr<RunSession> runEngines(DatasetPtr dataset, const SlamOptions& options,
                                              const std::vector<std::string>& engines,
                                              const EventStreamOptions& span = {}) {
  std::vector<std::unique_ptr<SlamEngine>> made;
  for (const auto& name : engines) made.push_back(makeEngine(name, options));
  auto session = std::make_unique<RunSession>(std::move(dataset), std::move(made), span);
  session->run();
  return session;
}

// The trajectory of engine `name` run alone with at most `threads` TBB threads (the
// determinism tests compare 1 and 2 threads).
inline std::vector<TimedPose> trajectoryWithThreads(DatasetPtr dataset, const std::string& name,
                                                    const SlamOptions& options,
                                                    std::size_t threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  return runEngines(std::move(dataset), options, {name})->engine(0).snapshot()->trajectory;
}

}  // namespace pfslam::test
