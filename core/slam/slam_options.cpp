#include "slam/slam_options.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "common/json_fields.h"

namespace pfslam {

SlamOptions parseSlamOptions(const nlohmann::json& document) {
  SlamOptions o;
  JsonFields root(document, "");
  std::string description;
  root.read("description", description);
  root.read("seed", o.seed);
  const auto section = [&](const char* key, auto parse) {
    JsonFields f = root.child(key);
    parse(f);
    f.finish();
  };
  section("filter", [&](JsonFields& f) { parseFilterOptions(f, o.filter); });
  section("motion", [&](JsonFields& f) { parseMotionOptions(f, o.motion); });
  section("scan", [&](JsonFields& f) { parseScanOptions(f, o.scan); });
  section("mapping", [&](JsonFields& f) { parseMappingOptions(f, o.mapping); });
  section("correlation", [&](JsonFields& f) { parseCorrelationOptions(f, o.correlation); });
  section("texture", [&](JsonFields& f) { parseTextureOptions(f, o.texture); });
  section("rbpf", [&](JsonFields& f) { parseRbpfOptions(f, o.rbpf); });
  o.texture.resolution = o.mapping.resolution;
  root.finish();
  return o;
}

nlohmann::json toJson(const SlamOptions& o) {
  return {{"seed", o.seed},
          {"filter", toJson(o.filter)},
          {"motion", toJson(o.motion)},
          {"scan", toJson(o.scan)},
          {"mapping", toJson(o.mapping)},
          {"correlation", toJson(o.correlation)},
          {"texture", toJson(o.texture)},
          {"rbpf", toJson(o.rbpf)}};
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

SlamOptions loadSlamOptions(const std::filesystem::path& file) {
  const nlohmann::json document = readPresetDocument(file);
  try {
    return parseSlamOptions(document);
  } catch (const ConfigError& e) {
    throw ConfigError(file.string() + ": " + e.what());
  }
}

void saveSlamOptions(const std::filesystem::path& file, const SlamOptions& options) {
  writeFileAtomically(file, [&](std::ostream& out) { out << toJson(options).dump(2) << '\n'; });
}

void applyOverride(nlohmann::json& document, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set " + assignment + ": expected key.path=value");
  }
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
  if (value.is_discarded()) value = text;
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

std::string presetForFormat(const std::string& format) {
  for (const char* family : {"carmen", "ece276a", "thor", "kaist"}) {
    if (format == family) return family;
  }
  return format == "sim" ? "demo" : "default";
}

}  // namespace pfslam
