#pragma once
// LoaderRegistry: the available dataset loaders; picks the one that scores a path
// highest (DESIGN.md, Loaders). openDataset() is the single entry point for apps.
#include <cstdint>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include "io/loader.h"

namespace pfslam {

class LoaderRegistry {
 public:
  // A registry holding the built-in loaders (CARMEN, ECE276A, THOR, KAIST, and the
  // dataset cache of io/dataset_cache.h).
  static LoaderRegistry withBuiltins();

  void add(std::unique_ptr<Loader> loader);
  const std::vector<std::unique_ptr<Loader>>& loaders() const { return loaders_; }
  // The loader with the highest positive score for `path`, or nullptr.
  const Loader* find(const std::string& path) const;
  // The loader named `name`, or nullptr.
  const Loader* byName(const std::string& name) const;

 private:
  std::vector<std::unique_ptr<Loader>> loaders_;
};

// The registry of built-in loaders (created once, thread-safe).
const LoaderRegistry& builtinLoaders();

// Opens a dataset file or folder with the best built-in loader, the simulated demo
// for "demo" / "demo:SEED" (seed an unsigned integer, default 1), or a stress scenario
// for "sim:SCENARIO" / "sim:SCENARIO:SEED" (sim/scenario.h: the records the CARMEN log
// of `pfslam sim --scenario` holds, in memory, scored by its ground truth; relations
// come with the written log). Throws DataError naming the path when it does not exist,
// no loader can read it, or the scenario is unknown (listing the known ones).
Dataset openDataset(const std::string& pathOrName, const LoadOptions& options = {},
                    ProgressFn progress = {}, std::stop_token stop = {});

// "sim:NAME" → (NAME, 1), "sim:NAME:SEED" → (NAME, SEED); nullopt for a name that does
// not start with "sim:". Throws DataError when SEED is not an unsigned integer. The
// scenario name itself is not checked (sim::checkScenarioName does).
std::optional<std::pair<std::string, std::uint64_t>> scenarioOf(const std::string& name);

}  // namespace pfslam
