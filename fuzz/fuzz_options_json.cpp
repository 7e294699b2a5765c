// Fuzzes preset/option JSON (core/slam/slam_options.h): parsing, every range check, the
// JSON round trip, and `--set key.path=value` assignments.
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "fuzz_files.h"
#include "slam/slam_options.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = pfslam::fuzz::asText(data, size);
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (!doc.is_discarded()) {
    try {
      const pfslam::SlamOptions o = pfslam::parseSlamOptions(doc);
      (void)pfslam::parseSlamOptions(pfslam::toJson(o));  // what it writes, it reads
    } catch (const pfslam::ConfigError&) {
    }
  }
  nlohmann::json preset = nlohmann::json::object();
  try {
    pfslam::applyOverride(preset, std::string(text.substr(0, text.find('\n'))));
    (void)pfslam::parseSlamOptions(preset);
  } catch (const pfslam::ConfigError&) {
  }
  return 0;
}
