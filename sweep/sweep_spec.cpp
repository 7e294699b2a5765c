#include "sweep/sweep_spec.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include "common/error.h"
#include "sim/scenario.h"
#include "sim/sim_loader.h"
#include "slam/engine_factory.h"
#include "slam/slam_options.h"
#include "sweep/spec_sampling.h"

namespace pfslam::sweep {
namespace {

// "sim:SCENARIO[:SEED]": the scenario must exist and SEED be an unsigned integer.
void checkSimDataset(const std::string& path, const std::string& name) {
  try {
    const auto scenario = scenarioOf(name);
    sim::checkScenarioName(scenario->first);
  } catch (const std::exception& e) {
    throw ConfigError(path + ": \"" + name + "\": " + e.what());
  }
}

// Rejects keys of `object` (at `path`) not in `allowed`; `object` must be an object.
void checkKeys(const nlohmann::json& object, const std::string& path,
               std::initializer_list<const char*> allowed) {
  if (!object.is_object()) throw ConfigError(path + ": expected an object");
  for (const auto& item : object.items()) {
    if (std::none_of(allowed.begin(), allowed.end(),
                     [&](const char* k) { return item.key() == k; })) {
      throw ConfigError((path.empty() ? "" : path + ".") + item.key() + ": unknown key");
    }
  }
}

const nlohmann::json& arrayAt(const nlohmann::json& parent, const char* key,
                              const std::string& path) {
  const auto& v = parent.at(key);
  if (!v.is_array()) throw ConfigError(path + ": expected an array");
  if (v.empty()) throw ConfigError(path + ": empty (expected at least one entry)");
  return v;
}

void flatten(const nlohmann::json& node, const std::string& prefix, nlohmann::json& out) {
  for (const auto& item : node.items()) {
    const std::string key = prefix.empty() ? item.key() : prefix + "." + item.key();
    if (item.value().is_object()) {
      flatten(item.value(), key, out);
    } else {
      out[key] = item.value();
    }
  }
}

// The option's default value; throws naming `path` for an unknown option or "seed".
const nlohmann::json& requireOption(const std::string& key, const std::string& path) {
  if (key == "seed") throw ConfigError(path + ": \"seed\" is swept with \"seeds\"");
  const auto& defaults = optionDefaults();
  const auto it = defaults.find(key);
  if (it == defaults.end()) throw ConfigError(path + ": unknown option \"" + key + "\"");
  return *it;
}

bool isCarmenLog(const std::string& name) {
  for (const char* ext : {".clf", ".log", ".clf.bz2", ".clf.gz", ".log.bz2", ".log.gz"}) {
    if (name.ends_with(ext)) return true;
  }
  return false;
}

SweepDataset parseDataset(const nlohmann::json& entry, const std::string& path,
                          const std::string& specPreset, const std::filesystem::path& baseDir) {
  SweepDataset d;
  std::string preset = specPreset;
  if (entry.is_object()) {
    checkKeys(entry, path, {"path", "preset"});
    if (!entry.contains("path") || !entry["path"].is_string())
      throw ConfigError(path + ".path: expected a string");
    d.name = entry["path"].get<std::string>();
    if (entry.contains("preset")) {
      if (!entry["preset"].is_string()) throw ConfigError(path + ".preset: expected a string");
      preset = entry["preset"].get<std::string>();
    }
  } else if (entry.is_string()) {
    d.name = entry.get<std::string>();
  } else {
    throw ConfigError(path + ": expected a dataset path, \"demo:SEED\" or {\"path\", \"preset\"}");
  }
  if (d.name == "demo" || d.name.starts_with("demo:")) {
    d.source = d.name;
    d.preset = preset.empty() ? "demo" : preset;
    return d;
  }
  if (d.name.starts_with("sim:")) {  // sim:SCENARIO[:SEED], a stress scenario in memory
    checkSimDataset(path, d.name);
    d.source = d.name;
    d.preset = preset.empty() ? "carmen" : preset;
    return d;
  }
  const std::filesystem::path p(d.name);
  d.source = (p.is_absolute() ? p : baseDir / p).lexically_normal().string();
  std::error_code ec;
  if (!std::filesystem::exists(d.source, ec))
    throw ConfigError(path + ": \"" + d.source + "\": no such file or folder");
  if (preset.empty() && isCarmenLog(d.name)) preset = "carmen";
  if (preset.empty())
    throw ConfigError(path + ": no preset for \"" + d.name +
                      "\" (give \"preset\" in the spec or in this entry)");
  d.preset = preset;
  return d;
}

std::vector<std::string> parseEngines(const nlohmann::json& doc) {
  if (!doc.contains("engines")) return {"pf"};
  const auto known = engineNames();
  std::vector<std::string> engines;
  const auto& list = arrayAt(doc, "engines", "engines");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = "engines[" + std::to_string(i) + "]";
    if (!list[i].is_string()) throw ConfigError(path + ": expected an engine name");
    const auto name = list[i].get<std::string>();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string names;
      for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
      throw ConfigError(path + ": unknown engine \"" + name + "\" (expected " + names + ")");
    }
    if (std::find(engines.begin(), engines.end(), name) == engines.end()) engines.push_back(name);
  }
  return engines;
}

std::vector<std::uint64_t> parseSeeds(const nlohmann::json& doc) {
  if (!doc.contains("seeds")) return {1};
  const auto& s = doc["seeds"];
  std::vector<std::uint64_t> seeds;
  const auto seedAt = [](const nlohmann::json& v, const std::string& path) {
    if (!v.is_number_integer() || v.get<long long>() < 0)
      throw ConfigError(path + ": expected a non-negative integer");
    return v.get<std::uint64_t>();
  };
  if (s.is_object()) {
    checkKeys(s, "seeds", {"from", "count"});
    const std::uint64_t from = s.contains("from") ? seedAt(s["from"], "seeds.from") : 1;
    const std::uint64_t count = s.contains("count") ? seedAt(s["count"], "seeds.count") : 0;
    if (count == 0) throw ConfigError("seeds.count: expected a positive integer");
    for (std::uint64_t i = 0; i < count; ++i) seeds.push_back(from + i);
    return seeds;
  }
  const auto& list = arrayAt(doc, "seeds", "seeds");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const auto seed = seedAt(list[i], "seeds[" + std::to_string(i) + "]");
    if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end()) seeds.push_back(seed);
  }
  return seeds;
}

std::optional<double> readTime(const nlohmann::json& run, const char* key) {
  if (!run.contains(key)) return std::nullopt;
  if (!run[key].is_number() || run[key].get<double>() < 0.0)
    throw ConfigError(std::string("run.") + key + ": expected a non-negative number (s)");
  return run[key].get<double>();
}

// Checks that `value` for `key` is accepted by the option parser over every dataset's
// base preset; the error names `path`.
void validateValue(const std::vector<nlohmann::json>& bases, const std::string& key,
                   const nlohmann::json& value, const std::string& path) {
  for (const auto& base : bases) {
    nlohmann::json doc = base;
    try {
      applyOverride(doc, key + "=" + value.dump());
      parseSlamOptions(doc);
    } catch (const ConfigError& e) {
      throw ConfigError(path + ": " + e.what());
    }
  }
}

}  // namespace

const nlohmann::json& optionDefaults() {
  static const nlohmann::json flat = [] {
    nlohmann::json out = nlohmann::json::object();
    flatten(toJson(SlamOptions{}), "", out);
    out.erase("seed");
    return out;
  }();
  return flat;
}

std::vector<std::string> SweepSpec::variedKeys() const {
  std::vector<std::string> keys;
  for (const auto& a : axes) keys.push_back(a.key);
  for (const auto& k : sampledKeys) keys.push_back(k);
  return keys;
}

SweepSpec parseSweepSpec(const nlohmann::json& doc, const std::filesystem::path& baseDir) {
  checkKeys(
      doc, "",
      {"description", "datasets", "engines", "preset", "set", "axes", "samples", "seeds", "run"});
  SweepSpec spec;
  spec.document = doc;
  std::string preset;
  if (doc.contains("preset")) {
    if (!doc["preset"].is_string()) throw ConfigError("preset: expected a preset name or file");
    preset = doc["preset"].get<std::string>();
  }
  if (!doc.contains("datasets")) throw ConfigError("datasets: missing (expected an array)");
  const auto& datasets = arrayAt(doc, "datasets", "datasets");
  std::vector<nlohmann::json> bases;
  for (std::size_t i = 0; i < datasets.size(); ++i) {
    const std::string path = "datasets[" + std::to_string(i) + "]";
    spec.datasets.push_back(parseDataset(datasets[i], path, preset, baseDir));
    try {
      std::filesystem::path file = findPreset(spec.datasets.back().preset);
      if (file.is_relative()) file = std::filesystem::absolute(file);
      spec.datasets.back().preset = file.string();
      bases.push_back(readPresetDocument(file));
    } catch (const ConfigError& e) {
      throw ConfigError(path + ": " + e.what());
    }
  }
  spec.engines = parseEngines(doc);
  if (doc.contains("set")) {
    if (!doc["set"].is_object()) throw ConfigError("set: expected an object of key.path: value");
    for (const auto& item : doc["set"].items()) {
      const std::string path = "set." + item.key();
      requireOption(item.key(), path);
      validateValue(bases, item.key(), item.value(), path);
      spec.fixed[item.key()] = item.value();
    }
  }
  if (doc.contains("axes")) {
    const auto& axes = doc["axes"];
    if (!axes.is_array()) throw ConfigError("axes: expected an array");
    for (std::size_t i = 0; i < axes.size(); ++i) {
      const std::string path = "axes[" + std::to_string(i) + "]";
      checkKeys(axes[i], path, {"key", "values", "range"});
      if (!axes[i].contains("key") || !axes[i]["key"].is_string())
        throw ConfigError(path + ".key: expected an option key path");
      SweepAxis axis{axes[i]["key"].get<std::string>(), {}};
      const bool integer = requireOption(axis.key, path + ".key").is_number_integer();
      axis.values = axisValues(axes[i], path, integer);
      for (std::size_t j = 0; j < axis.values.size(); ++j) {
        validateValue(bases, axis.key, axis.values[j], path + ".values[" + std::to_string(j) + "]");
      }
      for (const auto& other : spec.axes) {
        if (other.key == axis.key) throw ConfigError(path + ".key: \"" + axis.key + "\" twice");
      }
      spec.axes.push_back(std::move(axis));
    }
  }
  if (doc.contains("samples")) {
    const SampledPoints points =
        samplePoints(doc["samples"], "samples", [&](const std::string& key, const std::string& p) {
          for (const auto& a : spec.axes) {
            if (a.key == key) throw ConfigError(p + ": \"" + key + "\" is also a grid axis");
          }
          return requireOption(key, p).is_number_integer();
        });
    spec.sampledKeys = points.keys;
    spec.samples = points.points;
    for (std::size_t i = 0; i < spec.samples.size(); ++i) {
      for (std::size_t k = 0; k < spec.sampledKeys.size(); ++k) {
        validateValue(
            bases, spec.sampledKeys[k], spec.samples[i][k],
            "samples.ranges[" + std::to_string(k) + "] (point " + std::to_string(i) + ")");
      }
    }
  }
  spec.seeds = parseSeeds(doc);
  if (doc.contains("run")) {
    checkKeys(doc["run"], "run", {"start", "end"});
    spec.start = readTime(doc["run"], "start");
    spec.end = readTime(doc["run"], "end");
    if (spec.start && spec.end && *spec.end <= *spec.start)
      throw ConfigError("run.end: expected a time after run.start");
  }
  return spec;
}

SweepSpec loadSweepSpec(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot open the sweep spec");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(file.string() + ": invalid JSON: " + e.what());
  }
  try {
    return parseSweepSpec(doc, std::filesystem::absolute(file).parent_path());
  } catch (const ConfigError& e) {
    throw ConfigError(file.string() + ": " + e.what());
  }
}

}  // namespace pfslam::sweep
