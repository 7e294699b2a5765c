#include "io/loader_registry.h"

#include <utility>

#include "io/carmen_loader.h"
#include "io/dataset_cache.h"
#include "io/ece276a_loader.h"
#include "io/kaist_loader.h"
#include "io/thor_loader.h"

namespace pfslam {

LoaderRegistry LoaderRegistry::withFileLoaders() {
  LoaderRegistry r;
  r.add(std::make_unique<CarmenLoader>());
  r.add(std::make_unique<Ece276aLoader>());
  r.add(std::make_unique<ThorLoader>());
  r.add(std::make_unique<KaistLoader>());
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

}  // namespace pfslam
