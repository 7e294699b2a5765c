#include "datasets/open_dataset.h"

#include <filesystem>
#include <memory>

#include "common/error.h"
#include "io/dataset_cache.h"
#include "sim/sim_loader.h"

namespace pfslam {

const LoaderRegistry& builtinLoaders() {
  static const LoaderRegistry registry = [] {
    LoaderRegistry r = LoaderRegistry::withFileLoaders();
    r.add(std::make_unique<SimLoader>());
    return r;
  }();
  return registry;
}

Dataset openDataset(const std::string& pathOrName, const LoadOptions& options, ProgressFn progress,
                    std::stop_token stop) {
  if (isDatasetCache(pathOrName)) {  // no other loader needs to sniff a cache's bytes
    return DatasetCacheLoader().load(pathOrName, options, progress, stop);
  }
  const Loader* loader = builtinLoaders().find(pathOrName);
  if (loader != nullptr) return loader->load(pathOrName, options, progress, stop);
  std::error_code ec;
  if (!std::filesystem::exists(pathOrName, ec)) {
    throw DataError("dataset '" + pathOrName +
                    "' not found (expected a file, a folder, demo[:SEED] or sim:SCENARIO[:SEED])");
  }
  throw DataError("no loader recognises '" + pathOrName +
                  "': expected a CARMEN log (.clf/.log[.gz|.bz2]), an ECE276A folder of "
                  "*NN.npz files, a THOR folder of train_*.mat files, a KAIST folder with "
                  "sensor_data/ and param/, or a dataset cache (.pfds)");
}

}  // namespace pfslam
