#pragma once
// The values of a sweep axis (explicit lists, linear or log ranges) and sampled points
// (uniform random or Latin hypercube, McKay, Beckman, Conover 1979) over option ranges.
// Draws use SplitMix64 (common/split_mix64.h), so a spec gives the same points with any
// standard library. Integer options are rounded and de-duplicated.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pfslam::sweep {

// {"values": [...]} or {"range": {"from", "to", "steps", "scale": "linear"|"log"}}; the
// steps include both ends. Throws ConfigError naming `path` (empty axis, bad range).
std::vector<nlohmann::json> axisValues(const nlohmann::json& axis, const std::string& path,
                                       bool integer);

struct SampledPoints {
  std::vector<std::string> keys;
  std::vector<std::vector<nlohmann::json>> points;  // points[i][k]: value of keys[k]
};

// {"method": "random"|"latin-hypercube", "count": N, "seed": S, "ranges": [{"key", "from",
// "to", "scale"}]}. `checkKey(key, path)` validates a key and says whether it is an
// integer option.
SampledPoints samplePoints(
    const nlohmann::json& samples, const std::string& path,
    const std::function<bool(const std::string&, const std::string&)>& checkKey);

}  // namespace pfslam::sweep
