#pragma once
// Renamed preset keys (preset schema 2, issue 13: rbpf nests the filter, grid and
// motion-noise options instead of copying their fields under GMapping's names). A preset
// of an earlier release still loads: each old key present is moved to its new key(s) and
// gives one warning naming both.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pfslam {

struct RenamedKey {
  const char* from;             // "rbpf.linearUpdate"
  std::vector<const char*> to;  // {"rbpf.mapping.updateDistance"}
};
const std::vector<RenamedKey>& renamedOptionKeys();

// Moves every old key of `document` to its new key(s); returns one warning per key
// moved ("rbpf.linearUpdate is now rbpf.mapping.updateDistance"). Throws ConfigError when
// a document holds both a key and its new name.
std::vector<std::string> migratePresetDocument(nlohmann::json& document);

// The key path(s) an option path stands for: itself, or the new keys of an old one
// (a warning is appended to `warnings`).
std::vector<std::string> renamedOptionKey(const std::string& path,
                                          std::vector<std::string>* warnings);

}  // namespace pfslam
