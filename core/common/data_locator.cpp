#include "common/data_locator.h"

#include <cstdlib>
#include <string_view>

namespace pfslam {

std::filesystem::path dataRoot() {
  if (const char* env = std::getenv("PFSLAM_DATA"); env != nullptr && *env != '\0') {
    return std::filesystem::path(env);
  }
  return std::filesystem::path(PFSLAM_DEFAULT_DATA_DIR).lexically_normal();
}

std::optional<std::filesystem::path> findDataFile(const std::string& relative) {
  std::filesystem::path p = dataRoot() / relative;
  std::error_code ec;
  if (std::filesystem::exists(p, ec)) return p;
  return std::nullopt;
}

bool dataRequired() {
  const char* env = std::getenv("PFSLAM_REQUIRE_DATA");
  if (env == nullptr) return false;
  std::string_view v(env);
  return !v.empty() && v != "0";
}

}  // namespace pfslam
