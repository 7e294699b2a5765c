#include "io/loader_registry.h"

#include <cstdint>
#include <filesystem>
#include <optional>

#include "common/error.h"
#include "io/carmen_loader.h"
#include "io/dataset_cache.h"
#include "io/ece276a_loader.h"
#include "io/kaist_loader.h"
#include "io/load_options.h"
#include "io/text_tokens.h"
#include "io/thor_loader.h"
#include "sim/demo_dataset.h"
#include "sim/scenario.h"

namespace pfslam {

LoaderRegistry LoaderRegistry::withBuiltins() {
  LoaderRegistry r;
  r.add(std::make_unique<CarmenLoader>());
  r.add(std::make_unique<Ece276aLoader>());
  r.add(std::make_unique<ThorLoader>());
  r.add(std::make_unique<KaistLoader>());
  r.add(std::make_unique<DatasetCacheLoader>());
  return r;
}

void LoaderRegistry::add(std::unique_ptr<Loader> loader) {
  loaders_.push_back(std::move(loader));
}

const Loader* LoaderRegistry::find(const std::string& path) const {
  const Loader* best = nullptr;
  int bestScore = 0;
  for (const auto& l : loaders_) {
    const int s = l->canRead(path);
    if (s > bestScore) {
      bestScore = s;
      best = l.get();
    }
  }
  return best;
}

const Loader* LoaderRegistry::byName(const std::string& name) const {
  for (const auto& l : loaders_) {
    if (l->name() == name) return l.get();
  }
  return nullptr;
}

const LoaderRegistry& builtinLoaders() {
  static const LoaderRegistry registry = LoaderRegistry::withBuiltins();
  return registry;
}

namespace {

// "demo" → seed 1, "demo:SEED" → SEED; nullopt for anything else.
std::optional<std::uint64_t> demoSeed(const std::string& name) {
  if (name == "demo") return 1;
  if (!name.starts_with("demo:")) return std::nullopt;
  std::uint64_t seed = 0;
  if (!parseInteger(std::string_view(name).substr(5), seed)) {
    throw DataError("dataset '" + name + "': expected demo:SEED with SEED an unsigned integer");
  }
  return seed;
}

}  // namespace

std::optional<std::pair<std::string, std::uint64_t>> scenarioOf(const std::string& name) {
  if (!name.starts_with("sim:")) return std::nullopt;
  const std::string rest = name.substr(4);
  const auto colon = rest.find(':');
  std::uint64_t seed = 1;
  if (colon != std::string::npos && !parseInteger(std::string_view(rest).substr(colon + 1), seed)) {
    throw DataError("dataset '" + name + "': expected sim:SCENARIO[:SEED] with SEED an " +
                    "unsigned integer");
  }
  return std::pair{rest.substr(0, colon), seed};
}

Dataset openDataset(const std::string& pathOrName, const LoadOptions& options, ProgressFn progress,
                    std::stop_token stop) {
  std::error_code ec;
  if (const auto seed = demoSeed(pathOrName); seed && !std::filesystem::exists(pathOrName, ec)) {
    validateLoadOptions(options);
    if (!reportProgress(progress, stop, 0, 1)) throw Cancelled();
    Dataset d = sim::makeDemoDataset(*seed);
    applyLoadOptions(d, options);
    reportProgress(progress, stop, 1, 1);
    return d;
  }
  if (const auto scenario = scenarioOf(pathOrName);
      scenario && !std::filesystem::exists(pathOrName, ec)) {
    validateLoadOptions(options);
    if (!reportProgress(progress, stop, 0, 1)) throw Cancelled();
    Dataset d;
    try {
      d = sim::makeScenarioDataset(scenario->first, scenario->second);
    } catch (const ConfigError& e) {
      throw DataError("dataset '" + pathOrName + "': " + e.what());
    }
    applyLoadOptions(d, options);
    reportProgress(progress, stop, 1, 1);
    return d;
  }
  if (!std::filesystem::exists(pathOrName, ec)) {
    throw DataError("dataset '" + pathOrName +
                    "' not found (expected a file, a folder, demo[:SEED] or sim:SCENARIO[:SEED])");
  }
  if (isDatasetCache(pathOrName)) {  // no other loader needs to sniff a cache's bytes
    return DatasetCacheLoader().load(pathOrName, options, progress, stop);
  }
  const Loader* loader = builtinLoaders().find(pathOrName);
  if (loader == nullptr) {
    throw DataError("no loader recognises '" + pathOrName +
                    "': expected a CARMEN log (.clf/.log[.gz|.bz2]), an ECE276A folder of "
                    "*NN.npz files, a THOR folder of train_*.mat files, a KAIST folder with "
                    "sensor_data/ and param/, or a dataset cache (.pfds)");
  }
  return loader->load(pathOrName, options, progress, stop);
}

}  // namespace pfslam
