#include "slam/preset_migration.h"

#include "common/error.h"

namespace pfslam {
namespace {

nlohmann::json::json_pointer pointer(std::string key) {
  for (char& c : key)
    if (c == '.') c = '/';
  return nlohmann::json::json_pointer("/" + key);
}

std::string warning(const RenamedKey& r) {
  std::string to;
  for (const char* k : r.to) to += (to.empty() ? "" : " and ") + std::string(k);
  return std::string(r.from) + " is now " + to + " (renamed key of an older preset)";
}

// Whether `key` is set, inside objects all the way down.
bool holds(const nlohmann::json& doc, const std::string& key) {
  const auto p = pointer(key);
  const auto parent = p.parent_pointer();
  return doc.contains(parent) && doc.at(parent).is_object() && doc.at(parent).contains(p.back());
}

}  // namespace

const std::vector<RenamedKey>& renamedOptionKeys() {
  static const std::vector<RenamedKey> keys = {
      {"rbpf.particles", {"rbpf.filter.particles"}},
      {"rbpf.resampleThreshold", {"rbpf.filter.resampleRatio"}},
      {"rbpf.linearUpdate", {"rbpf.mapping.updateDistance"}},
      {"rbpf.angularUpdate", {"rbpf.mapping.updateAngle"}},
      {"rbpf.resolution", {"rbpf.mapping.resolution"}},
      {"rbpf.logOddsHit", {"rbpf.mapping.logOddsHit"}},
      {"rbpf.logOddsMiss", {"rbpf.mapping.logOddsMiss"}},
      {"rbpf.logOddsMin", {"rbpf.mapping.logOddsMin"}},
      {"rbpf.logOddsMax", {"rbpf.mapping.logOddsMax"}},
      {"rbpf.occupiedThreshold", {"rbpf.mapping.occupiedThreshold"}},
      {"rbpf.freeThreshold", {"rbpf.mapping.freeThreshold"}},
      {"rbpf.srr", {"rbpf.motion.alpha3"}},
      {"rbpf.srt", {"rbpf.motion.alpha4"}},
      {"rbpf.str", {"rbpf.motion.alpha2"}},
      {"rbpf.stt", {"rbpf.motion.alpha1"}},
      {"rbpf.sigmaXY0", {"rbpf.motion.sigmaX"}},
      {"rbpf.sigmaTheta0", {"rbpf.motion.sigmaTheta"}},
  };
  return keys;
}

std::vector<std::string> migratePresetDocument(nlohmann::json& document) {
  std::vector<std::string> warnings;
  if (!document.is_object()) return warnings;
  for (const RenamedKey& r : renamedOptionKeys()) {
    if (!holds(document, r.from)) continue;
    const auto from = pointer(r.from);
    const nlohmann::json value = document.at(from);
    for (const char* to : r.to) {
      if (holds(document, to)) {
        throw ConfigError(std::string(r.from) + ": renamed to " + to +
                          ", which the preset also sets (keep only " + to + ")");
      }
    }
    document.at(from.parent_pointer()).erase(from.back());
    for (const char* to : r.to) {
      const auto target = pointer(to);
      if (!document.contains(target.parent_pointer()) ||
          !document.at(target.parent_pointer()).is_object()) {
        if (document.contains(target.parent_pointer())) {
          throw ConfigError(target.parent_pointer().to_string().substr(1) + ": expected an object");
        }
        document[target.parent_pointer()] = nlohmann::json::object();
      }
      document[target] = value;
    }
    warnings.push_back(warning(r));
  }
  return warnings;
}

std::vector<std::string> renamedOptionKey(const std::string& path,
                                          std::vector<std::string>* warnings) {
  for (const RenamedKey& r : renamedOptionKeys()) {
    if (path != r.from) continue;
    if (warnings) warnings->push_back(warning(r));
    return {r.to.begin(), r.to.end()};
  }
  return {path};
}

}  // namespace pfslam
