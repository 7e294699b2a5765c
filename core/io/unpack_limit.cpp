#include "io/unpack_limit.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>

namespace pfslam {
namespace {

std::mutex& limitMutex() {
  static std::mutex m;
  return m;
}

UnpackLimit& current() {
  static UnpackLimit limit = [] {
    UnpackLimit l;
    if (const char* env = std::getenv("PFSLAM_MAX_UNPACK_RATIO"); env && *env) {
      char* end = nullptr;
      const double r = std::strtod(env, &end);
      if (end != env && *end == '\0' && r >= 0.0 && std::isfinite(r)) l.ratio = r;
    }
    return l;
  }();
  return limit;
}

}  // namespace

std::size_t UnpackLimit::capFor(std::size_t compressedBytes) const {
  constexpr auto kMax = std::numeric_limits<std::size_t>::max();
  if (!(ratio > 0.0)) return kMax;
  const double cap = ratio * static_cast<double>(compressedBytes);
  if (cap >= static_cast<double>(kMax)) return kMax;
  return std::max(floorBytes, static_cast<std::size_t>(cap));
}

std::string UnpackLimit::describe(std::size_t compressedBytes) const {
  return "unpacks to more than " + std::to_string(capFor(compressedBytes)) + " bytes (" +
         std::to_string(static_cast<long long>(ratio)) + "x its " +
         std::to_string(compressedBytes) +
         " compressed bytes); if the input is genuine, raise the limit with "
         "--max-unpack-ratio or PFSLAM_MAX_UNPACK_RATIO (0 = no limit)";
}

UnpackLimit unpackLimit() {
  std::lock_guard lock(limitMutex());
  return current();
}

void setUnpackLimit(const UnpackLimit& limit) {
  std::lock_guard lock(limitMutex());
  current() = limit;
}

}  // namespace pfslam
