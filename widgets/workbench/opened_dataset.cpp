#include "workbench/opened_dataset.h"

#include <system_error>

namespace pfslam {

std::filesystem::path relationsFileFor(const std::string& sourcePath) {
  if (sourcePath.empty()) return {};
  const std::filesystem::path p(sourcePath);
  std::string stem = p.filename().string();
  stem = stem.substr(0, stem.find('.'));
  if (stem.empty()) return {};
  const auto candidate = p.parent_path() / (stem + ".relations");
  std::error_code error;
  return std::filesystem::is_regular_file(candidate, error) ? candidate : std::filesystem::path();
}

}  // namespace pfslam
