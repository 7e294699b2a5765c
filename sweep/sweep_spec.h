#pragma once
// SweepSpec: what `pfslam sweep SPEC` runs — datasets × engines × option axes × seeds
// over a base preset (DESIGN.md, Sweeps; schema: resources/sweep.schema.json). Parsing is
// strict and complete before any run starts: an unknown key or option, an empty axis, a
// bad range or a value the option parser rejects is a ConfigError naming the key path
// ("axes[1].values[2]: filter.particles: expected a non-negative integer").
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pfslam::sweep {

// One dataset of the sweep: `name` as written in the spec (part of the run ids: a spec
// moved between machines keeps its ids), `source` what `pfslam run` opens (a path made
// absolute against the spec's folder, or "demo:SEED").
struct SweepDataset {
  std::string name;
  std::string source;
  std::string preset;  // base preset of this dataset's runs (file path or name)
};

// A grid axis: one option key and its values (lists, or linear/log ranges expanded).
struct SweepAxis {
  std::string key;  // option key path, e.g. "filter.particles"
  std::vector<nlohmann::json> values;
};

struct SweepSpec {
  std::vector<SweepDataset> datasets;
  std::vector<std::string> engines;                 // each run runs one engine
  nlohmann::json fixed = nlohmann::json::object();  // "set": key path → value, every run
  std::vector<SweepAxis> axes;                      // cartesian product
  // Sampled points (random or Latin hypercube): each point sets every sampled key.
  std::vector<std::string> sampledKeys;
  std::vector<std::vector<nlohmann::json>> samples;
  std::vector<std::uint64_t> seeds;
  std::optional<double> start, end;  // `pfslam run --start/--end`, s from the first stamp
  nlohmann::json document;           // the spec as read (copied into the sweep folder)

  // Every key that varies across runs: axes' keys, then sampled keys.
  std::vector<std::string> variedKeys() const;
};

// Parses and validates a spec document. `baseDir` resolves relative dataset paths.
// Throws ConfigError naming the key path.
SweepSpec parseSweepSpec(const nlohmann::json& document, const std::filesystem::path& baseDir);
// Reads SPEC (JSON) and parses it; errors are prefixed with the file name.
SweepSpec loadSweepSpec(const std::filesystem::path& file);

// Flat key paths of every option with its default (toJson(SlamOptions{})): "filter.particles".
const nlohmann::json& optionDefaults();

}  // namespace pfslam::sweep
