#include "slam/options_reference.h"

#include <cstdio>
#include <sstream>

#include "slam/slam_options.h"

namespace pfslam {
namespace {

std::string section(const std::string& key) {
  const auto dot = key.find('.');
  return dot == std::string::npos ? std::string() : key.substr(0, dot);
}

std::string defaultText(const OptionInfo& info) {
  if (info.defaultValue.is_number_float()) return optionNumberText(info.defaultValue.get<double>());
  if (info.defaultValue.is_string()) return info.defaultValue.get<std::string>();
  return info.defaultValue.dump();
}

// Markdown table cells must not hold a bare '|'.
std::string cell(std::string text) {
  for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2))
    text.replace(at, 1, "\\|");
  return text;
}

const char* sectionTitle(const std::string& name) {
  if (name.empty()) return "Run";
  if (name == "filter") return "filter — particle filter (pf)";
  if (name == "motion") return "motion — motion noise (pf)";
  if (name == "scan") return "scan — beams used (every engine)";
  if (name == "mapping") return "mapping — occupancy grid (dr, pf)";
  if (name == "correlation") return "correlation — laser-grid correlation (pf)";
  if (name == "texture") return "texture — floor texture maps (pf, rbpf)";
  if (name == "rbpf") return "rbpf — Rao-Blackwellized PF (rbpf)";
  return "";
}

}  // namespace

nlohmann::json optionsJson() {
  nlohmann::json out = nlohmann::json::array();
  for (const OptionInfo& info : slamOptionTable().infos()) {
    nlohmann::json row{{"key", info.key},   {"type", optionTypeName(info.type)},
                       {"unit", info.unit}, {"default", info.defaultValue},
                       {"help", info.help}, {"engines", nlohmann::json::array()}};
    for (const char* e : {"dr", "pf", "rbpf"})
      if (optionEngineNames(info.engines).find(e) != std::string::npos) row["engines"].push_back(e);
    if (info.type == OptionType::Choice) row["choices"] = info.choices;
    const OptionBounds& b = info.bounds;
    if (info.type != OptionType::Choice && info.type != OptionType::Boolean) {
      if (std::isfinite(b.min)) row["min"] = b.min, row["minOpen"] = b.minOpen;
      if (std::isfinite(b.max)) row["max"] = b.max, row["maxOpen"] = b.maxOpen;
    }
    out.push_back(std::move(row));
  }
  return out;
}

std::string optionsText() {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof line, "%-34s %-8s %-14s %-22s %-10s %-12s %s\n", "key", "type",
                "default", "range", "unit", "engines", "help");
  out << line;
  for (const OptionInfo& info : slamOptionTable().infos()) {
    std::snprintf(line, sizeof line, "%-34s %-8s %-14s %-22s %-10s %-12s %s\n", info.key.c_str(),
                  optionTypeName(info.type), defaultText(info).c_str(),
                  optionBoundsText(info).c_str(), info.unit.c_str(),
                  optionEngineNames(info.engines).c_str(), info.help.c_str());
    out << line;
  }
  return out.str();
}

std::string optionsMarkdown() {
  std::ostringstream out;
  out << "# Options reference\n\n"
         "Generated from the option schema (core/slam/slam_options.cpp: slamOptionTable(), the\n"
         "component tables in core/*/\\*_options.cpp) by `pfslam options --markdown`; do not\n"
         "edit by hand (test_option_schema fails when this file is out of date).\n"
         "Keys are paths in a preset (resources/presets/*.json) and in `pfslam run --set\n"
         "key=value`. Ranges are hard bounds: a value outside is an error naming the key.\n";
  std::string current = "\x01";
  for (const OptionInfo& info : slamOptionTable().infos()) {
    if (section(info.key) != current) {
      current = section(info.key);
      out << "\n## " << sectionTitle(current) << "\n\n"
          << "| key | type | default | range | unit | engines | help |\n"
          << "|---|---|---|---|---|---|---|\n";
    }
    out << "| `" << info.key << "` | " << optionTypeName(info.type) << " | "
        << cell(defaultText(info)) << " | " << cell(optionBoundsText(info)) << " | " << info.unit
        << " | " << optionEngineNames(info.engines) << " | " << cell(info.help) << " |\n";
  }
  return out.str();
}

}  // namespace pfslam
