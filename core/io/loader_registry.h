#pragma once
// LoaderRegistry: a set of dataset loaders; picks the one that scores a path highest
// (DESIGN.md, Loaders). The registry apps use, with the simulator registered beside the
// file loaders, and openDataset(), their single entry point, are in
// datasets/open_dataset.h (above io and sim, so loaders depend on neither).
#include <memory>
#include <string>
#include <vector>

#include "io/loader.h"

namespace pfslam {

class LoaderRegistry {
 public:
  // A registry holding the file loaders of io/ (CARMEN, ECE276A, THOR, KAIST, and the
  // dataset cache of io/dataset_cache.h).
  static LoaderRegistry withFileLoaders();

  void add(std::unique_ptr<Loader> loader);
  const std::vector<std::unique_ptr<Loader>>& loaders() const { return loaders_; }
  // The loader with the highest positive score for `path`, or nullptr.
  const Loader* find(const std::string& path) const;
  // The loader named `name`, or nullptr.
  const Loader* byName(const std::string& name) const;

 private:
  std::vector<std::unique_ptr<Loader>> loaders_;
};

}  // namespace pfslam
