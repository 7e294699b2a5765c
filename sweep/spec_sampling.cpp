#include "sweep/spec_sampling.h"

#include <cmath>
#include <numeric>

#include "common/error.h"
#include "common/split_mix64.h"

namespace pfslam::sweep {
namespace {

double number(const nlohmann::json& object, const char* key, const std::string& path) {
  if (!object.contains(key) || !object[key].is_number() ||
      !std::isfinite(object[key].get<double>()))
    throw ConfigError(path + "." + key + ": expected a number");
  return object[key].get<double>();
}

struct Interval {
  double from = 0.0, to = 0.0;
  bool log = false;
  // The value at fraction u in [0, 1] (geometric interpolation on a log scale).
  double at(double u) const { return log ? from * std::pow(to / from, u) : from + (to - from) * u; }
};

Interval readInterval(const nlohmann::json& r, const std::string& path) {
  Interval in{number(r, "from", path), number(r, "to", path), false};
  if (r.contains("scale")) {
    const auto& s = r["scale"];
    if (!s.is_string() || (s != "linear" && s != "log"))
      throw ConfigError(path + ".scale: expected \"linear\" or \"log\"");
    in.log = s == "log";
  }
  if (in.log && (in.from <= 0.0 || in.to <= 0.0))
    throw ConfigError(path + ": a log scale needs positive \"from\" and \"to\"");
  return in;
}

// A non-negative JSON integer (parsed text is unsigned, a value built from an int signed).
bool isCount(const nlohmann::json& v) {
  return v.is_number_integer() && v.get<long long>() >= 0;
}

nlohmann::json valueOf(double v, bool integer) {
  if (integer) return static_cast<long long>(std::llround(v));
  return v;
}

void pushUnique(std::vector<nlohmann::json>& values, nlohmann::json v) {
  for (const auto& existing : values) {
    if (existing == v) return;
  }
  values.push_back(std::move(v));
}

}  // namespace

std::vector<nlohmann::json> axisValues(const nlohmann::json& axis, const std::string& path,
                                       bool integer) {
  const bool hasValues = axis.contains("values"), hasRange = axis.contains("range");
  if (hasValues == hasRange) throw ConfigError(path + ": expected either \"values\" or \"range\"");
  std::vector<nlohmann::json> values;
  if (hasValues) {
    const auto& list = axis["values"];
    if (!list.is_array()) throw ConfigError(path + ".values: expected an array");
    if (list.empty()) throw ConfigError(path + ".values: empty axis (expected at least one value)");
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (list[i].is_object() || list[i].is_array() || list[i].is_null())
        throw ConfigError(path + ".values[" + std::to_string(i) +
                          "]: expected a number, "
                          "true/false or a string");
      pushUnique(values, list[i]);
    }
    return values;
  }
  const auto& r = axis["range"];
  const std::string rp = path + ".range";
  if (!r.is_object()) throw ConfigError(rp + ": expected an object");
  for (const auto& item : r.items()) {
    if (item.key() != "from" && item.key() != "to" && item.key() != "steps" &&
        item.key() != "scale")
      throw ConfigError(rp + "." + item.key() + ": unknown key");
  }
  const Interval in = readInterval(r, rp);
  if (!r.contains("steps") || !isCount(r["steps"]) || r["steps"].get<int>() < 1)
    throw ConfigError(rp + ".steps: expected a positive integer");
  const int steps = r["steps"].get<int>();
  for (int i = 0; i < steps; ++i) {
    pushUnique(values, valueOf(in.at(steps == 1 ? 0.0 : double(i) / (steps - 1)), integer));
  }
  return values;
}

SampledPoints samplePoints(
    const nlohmann::json& s, const std::string& path,
    const std::function<bool(const std::string&, const std::string&)>& checkKey) {
  if (!s.is_object()) throw ConfigError(path + ": expected an object");
  for (const auto& item : s.items()) {
    if (item.key() != "method" && item.key() != "count" && item.key() != "seed" &&
        item.key() != "ranges")
      throw ConfigError(path + "." + item.key() + ": unknown key");
  }
  const std::string method = s.value("method", std::string("latin-hypercube"));
  if (method != "random" && method != "latin-hypercube")
    throw ConfigError(path + ".method: expected \"random\" or \"latin-hypercube\"");
  if (!s.contains("count") || !isCount(s["count"]) || s["count"].get<int>() < 1)
    throw ConfigError(path + ".count: expected a positive integer");
  const auto count = s["count"].get<std::size_t>();
  std::uint64_t seed = 1;
  if (s.contains("seed")) {
    if (!isCount(s["seed"])) throw ConfigError(path + ".seed: expected a non-negative integer");
    seed = s["seed"].get<std::uint64_t>();
  }
  if (!s.contains("ranges") || !s["ranges"].is_array() || s["ranges"].empty())
    throw ConfigError(path + ".ranges: expected a non-empty array of {key, from, to, scale}");
  SampledPoints out;
  std::vector<Interval> intervals;
  std::vector<bool> integer;
  for (std::size_t k = 0; k < s["ranges"].size(); ++k) {
    const auto& r = s["ranges"][k];
    const std::string rp = path + ".ranges[" + std::to_string(k) + "]";
    if (!r.is_object() || !r.contains("key") || !r["key"].is_string())
      throw ConfigError(rp + ".key: expected an option key path");
    const std::string key = r["key"].get<std::string>();
    for (const auto& existing : out.keys) {
      if (existing == key) throw ConfigError(rp + ".key: \"" + key + "\" twice");
    }
    integer.push_back(checkKey(key, rp + ".key"));
    intervals.push_back(readInterval(r, rp));
    out.keys.push_back(key);
  }
  SplitMix64Stream rng(seed);
  out.points.assign(count, std::vector<nlohmann::json>(out.keys.size()));
  for (std::size_t k = 0; k < out.keys.size(); ++k) {
    // Latin hypercube: one point per stratum [i/N, (i+1)/N) of each dimension, strata
    // shuffled independently per dimension (Fisher–Yates).
    std::vector<std::size_t> strata(count);
    std::iota(strata.begin(), strata.end(), std::size_t{0});
    for (std::size_t i = count; i > 1; --i) std::swap(strata[i - 1], strata[rng.next() % i]);
    for (std::size_t i = 0; i < count; ++i) {
      const double u =
          method == "random" ? rng.uniform() : (double(strata[i]) + rng.uniform()) / double(count);
      out.points[i][k] = valueOf(intervals[k].at(u), integer[k]);
    }
  }
  return out;
}

}  // namespace pfslam::sweep
