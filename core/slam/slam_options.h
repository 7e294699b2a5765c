#pragma once
// SlamOptions: every component's options with in-class defaults, read from JSON presets
// (resources/presets/*.json) strictly — an unknown or mistyped key is a ConfigError
// naming its path (DESIGN.md, Configuration) — and overridden by "key.path=value".
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "filter/filter_options.h"
#include "mapping/mapping_options.h"
#include "motion/motion_options.h"
#include "observation/correlation_options.h"
#include "slam/rbpf_options.h"
#include "texture/texture_options.h"

namespace pfslam {

struct SlamOptions {
  std::uint64_t seed = 1;  // random streams derive from (seed, step, particle)
  FilterOptions filter;
  MotionOptions motion;
  ScanOptions scan;
  MappingOptions mapping;
  CorrelationOptions correlation;
  TextureOptions texture;  // texture.resolution is set to mapping.resolution by the engine
  RbpfOptions rbpf;        // the "rbpf" engine (slam/rbpf_options.h)
};

// Parses a preset document ({"seed", "filter", "motion", "scan", "mapping",
// "correlation", "texture", "rbpf"}, every section optional; "description" is free text). Throws
// ConfigError.
SlamOptions parseSlamOptions(const nlohmann::json& document);
nlohmann::json toJson(const SlamOptions& options);

// Reads a preset file. Throws ConfigError naming the file for unreadable or invalid JSON.
nlohmann::json readPresetDocument(const std::filesystem::path& file);
SlamOptions loadSlamOptions(const std::filesystem::path& file);
// Writes the options as a preset file (atomically).
void saveSlamOptions(const std::filesystem::path& file, const SlamOptions& options);

// Applies "a.b.c=value" to the document: value is parsed as JSON (number, true/false,
// quoted string, …) and taken as a plain string otherwise. Throws ConfigError when the
// assignment has no '=' or a path element is not an object.
void applyOverride(nlohmann::json& document, const std::string& assignment);

// Folders searched for named presets: $PFSLAM_PRESETS_DIR, the source tree's
// resources/presets, <exe>/../share/pfslam/presets, the install prefix's share folder.
std::vector<std::filesystem::path> presetSearchPath();
// A preset given as a file path or a name ("carmen" → carmen.json in the search path).
// Throws ConfigError listing where it looked.
std::filesystem::path findPreset(const std::string& nameOrPath);
// The default preset family of a dataset format ("carmen", "ece276a", "thor", "kaist",
// "sim" → "demo"), or "default".
std::string presetForFormat(const std::string& format);

}  // namespace pfslam
