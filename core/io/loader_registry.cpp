#include "io/loader_registry.h"

#include <filesystem>

#include "common/error.h"
#include "io/carmen_loader.h"
#include "io/ece276a_loader.h"

namespace pfslam {

LoaderRegistry LoaderRegistry::withBuiltins() {
  LoaderRegistry r;
  r.add(std::make_unique<CarmenLoader>());
  r.add(std::make_unique<Ece276aLoader>());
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

Dataset openDataset(const std::string& pathOrName, const LoadOptions& options, ProgressFn progress,
                    std::stop_token stop) {
  std::error_code ec;
  if (!std::filesystem::exists(pathOrName, ec)) {
    throw DataError("dataset '" + pathOrName +
                    "' not found (expected a file, a folder or demo[:SEED])");
  }
  const Loader* loader = builtinLoaders().find(pathOrName);
  if (loader == nullptr) {
    throw DataError("no loader recognises '" + pathOrName +
                    "': expected a CARMEN log (.clf/.log[.gz|.bz2]), an ECE276A folder of "
                    "*NN.npz files, a THOR folder of train_*.mat files or a KAIST folder with "
                    "sensor_data/ and param/");
  }
  return loader->load(pathOrName, options, progress, stop);
}

}  // namespace pfslam
