#pragma once
// The options reference, generated from the schema (slam_options.h: slamOptionTable()):
// `pfslam options` prints the text table or, with --json, the JSON list; docs/options.md
// is optionsMarkdown() (`pfslam options --markdown > docs/options.md`; a test fails when
// the file is out of date).
#include <string>

#include <nlohmann/json.hpp>

namespace pfslam {

// One object per option: key, type, unit, default, bounds (min/max, open ends) or
// choices, help, engines.
nlohmann::json optionsJson();
// One line per option: key, type, default, bounds, unit, engines, help.
std::string optionsText();
// docs/options.md: one table per component.
std::string optionsMarkdown();

}  // namespace pfslam
