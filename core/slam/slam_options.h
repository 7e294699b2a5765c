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

// The schema of every option (common/option_schema.h): the component tables nested under
// "filter", "motion", "scan", "mapping", "correlation", "texture", "rbpf", with the engines
// that use each row.
const OptionTable<SlamOptions>& slamOptionTable();

// Parses a preset document ({"seed", "filter", "motion", "scan", "mapping",
// "correlation", "texture", "rbpf"}, every section optional; "description" is free text).
// Renamed keys of older presets are migrated (slam/preset_migration.h), one warning
// each, appended to `warnings` (or written to stderr when null). Throws ConfigError.
SlamOptions parseSlamOptions(const nlohmann::json& document,
                             std::vector<std::string>* warnings = nullptr);
nlohmann::json toJson(const SlamOptions& options);

// Reads a preset file. Throws ConfigError naming the file for unreadable or invalid JSON.
nlohmann::json readPresetDocument(const std::filesystem::path& file);
SlamOptions loadSlamOptions(const std::filesystem::path& file,
                            std::vector<std::string>* warnings = nullptr);
// Writes the options as a preset file (atomically).
void saveSlamOptions(const std::filesystem::path& file, const SlamOptions& options);

// Applies "a.b.c=value" to the document: value is parsed as JSON (number, true/false,
// quoted string, …) and taken as a plain string otherwise; a renamed key is written to
// its new name with a warning (as parseSlamOptions). Throws ConfigError when the
// assignment has no '=' or a path element is not an object.
void applyOverride(nlohmann::json& document, const std::string& assignment,
                   std::vector<std::string>* warnings = nullptr);

// What an engine ("dr", "pf", "rbpf") reads of the shared components: its particle
// count (0 for dr) and the key holding it ("" for dr), and its grid's options (rbpf:
// rbpf.mapping; dr and pf: mapping).
std::size_t engineParticles(const SlamOptions& options, const std::string& engine);
std::string engineParticlesKey(const std::string& engine);
const MappingOptions& engineMapping(const SlamOptions& options, const std::string& engine);
MappingOptions& engineMapping(SlamOptions& options, const std::string& engine);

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
