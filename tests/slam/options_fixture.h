#pragma once
// Parsing SLAM options from JSON text in tests: the error message, if any.
#include <string>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "slam/slam_options.h"

namespace pfslam::test {

// The ConfigError message of parsing `text`, or "" when it parses.
inline std::string parseError(const std::string& text) {
  try {
    parseSlamOptions(nlohmann::json::parse(text));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return {};
}

}  // namespace pfslam::test
