#include "slam/slam_options.h"

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common/atomic_file.h"
#include "slam/preset_migration.h"

namespace pfslam {
namespace {

// Warnings go to `out` when given, to stderr otherwise (every caller sees them).
void reportWarnings(const std::vector<std::string>& warnings, std::vector<std::string>* out) {
  for (const auto& w : warnings) {
    if (out)
      out->push_back(w);
    else
      std::cerr << "pfslam: warning: " << w << '\n';
  }
}

void setOptionValue(nlohmann::json& document, const std::string& path,
                    const nlohmann::json& value) {
  nlohmann::json* node = &document;
  std::stringstream keys(path);
  std::string key, walked;
  std::getline(keys, key, '.');
  for (std::string next; std::getline(keys, next, '.'); key = next) {
    walked += (walked.empty() ? "" : ".") + key;
    if (!node->is_object()) throw ConfigError(walked + ": expected an object");
    node = &(*node)[key];
    if (node->is_null()) *node = nlohmann::json::object();
  }
  if (!node->is_object()) throw ConfigError(path + ": expected an object above the key");
  (*node)[key] = value;
}

}  // namespace

const OptionTable<SlamOptions>& slamOptionTable() {
  static const OptionTable<SlamOptions> table = [] {
    using S = SlamOptions;
    OptionTable<S> t;
    t.add("seed", &S::seed, "", unbounded(),
          "Random streams derive from (seed, step, particle): a seeded run is repeatable");
    t.usedBy(kEnginePf | kEngineRbpf);
    t.nest("filter", &S::filter, filterOptionTable(), {{}, kEnginePf, {}});
    t.nest("motion", &S::motion, motionOptionTable(), {{}, kEnginePf, {}});
    t.nest("scan", &S::scan, scanOptionTable(), {{}, kEngineDr | kEnginePf | kEngineRbpf, {}});
    t.nest("mapping", &S::mapping, mappingOptionTable(), {{}, kEngineDr | kEnginePf, {}});
    t.nest("correlation", &S::correlation, correlationOptionTable(), {{}, kEnginePf, {}});
    t.nest("texture", &S::texture, textureOptionTable(), {{}, kEnginePf | kEngineRbpf, {}});
    t.nest("rbpf", &S::rbpf, rbpfOptionTable(), {{}, kEngineRbpf, {}});
    return t;
  }();
  return table;
}

SlamOptions parseSlamOptions(const nlohmann::json& document, std::vector<std::string>* warnings) {
  if (!document.is_object()) throw ConfigError("options: expected an object");
  nlohmann::json doc = document;
  const std::vector<std::string> renamed = migratePresetDocument(doc);
  reportWarnings(renamed, warnings);
  if (const auto it = doc.find("description"); it != doc.end()) {
    if (!it->is_string()) throw ConfigError("description: expected a string");
    doc.erase(it);  // free text, not an option
  }
  SlamOptions o;
  slamOptionTable().parse(doc, o);
  o.texture.resolution = o.mapping.resolution;
  return o;
}

nlohmann::json toJson(const SlamOptions& o) {
  return slamOptionTable().toJson(o);
}

nlohmann::json readPresetDocument(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot open the preset");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw ConfigError(file.string() + ": invalid JSON: " + e.what());
  }
}

SlamOptions loadSlamOptions(const std::filesystem::path& file, std::vector<std::string>* warnings) {
  const nlohmann::json document = readPresetDocument(file);
  try {
    std::vector<std::string> renamed;
    SlamOptions o = parseSlamOptions(document, &renamed);
    for (auto& w : renamed) w = file.string() + ": " + w;
    reportWarnings(renamed, warnings);
    return o;
  } catch (const ConfigError& e) {
    throw ConfigError(file.string() + ": " + e.what());
  }
}

void saveSlamOptions(const std::filesystem::path& file, const SlamOptions& options) {
  writeFileAtomically(file, [&](std::ostream& out) { out << toJson(options).dump(2) << '\n'; });
}

void applyOverride(nlohmann::json& document, const std::string& assignment,
                   std::vector<std::string>* warnings) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set " + assignment + ": expected key.path=value");
  }
  const std::string text = assignment.substr(eq + 1);
  nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
  if (value.is_discarded()) value = text;
  std::vector<std::string> renamed;
  for (const std::string& path : renamedOptionKey(assignment.substr(0, eq), &renamed))
    setOptionValue(document, path, value);
  for (auto& w : renamed) w = "--set " + assignment + ": " + w;
  reportWarnings(renamed, warnings);
}

std::vector<std::filesystem::path> presetSearchPath() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("PFSLAM_PRESETS_DIR"); env && *env) dirs.emplace_back(env);
  dirs.emplace_back(PFSLAM_SOURCE_PRESETS_DIR);
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "pfslam" / "presets");
  dirs.emplace_back(PFSLAM_INSTALL_PRESETS_DIR);
  return dirs;
}

std::filesystem::path findPreset(const std::string& nameOrPath) {
  const std::filesystem::path direct(nameOrPath);
  if (direct.has_extension() || direct.has_parent_path()) {
    if (std::filesystem::is_regular_file(direct)) return direct;
    throw ConfigError("preset " + nameOrPath + ": no such file");
  }
  std::string looked;
  for (const auto& dir : presetSearchPath()) {
    const auto file = dir / (nameOrPath + ".json");
    if (std::filesystem::is_regular_file(file)) return file;
    looked.append(1, ' ').append(dir.string());
  }
  throw ConfigError("preset " + nameOrPath + ": not found (looked in" + looked + ")");
}

std::size_t engineParticles(const SlamOptions& o, const std::string& engine) {
  if (engine == "rbpf") return o.rbpf.filter.particles;
  return engine == "pf" ? o.filter.particles : 0;
}

std::string engineParticlesKey(const std::string& engine) {
  if (engine == "rbpf") return "rbpf.filter.particles";
  return engine == "pf" ? "filter.particles" : "";
}

const MappingOptions& engineMapping(const SlamOptions& o, const std::string& engine) {
  return engine == "rbpf" ? o.rbpf.mapping : o.mapping;
}

MappingOptions& engineMapping(SlamOptions& o, const std::string& engine) {
  return engine == "rbpf" ? o.rbpf.mapping : o.mapping;
}

std::string presetForFormat(const std::string& format) {
  for (const char* family : {"carmen", "ece276a", "thor", "kaist"}) {
    if (format == family) return family;
  }
  return format == "sim" ? "demo" : "default";
}

}  // namespace pfslam
