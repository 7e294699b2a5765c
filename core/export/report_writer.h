#pragma once
// report.json of `pfslam run`: a JSON document written atomically, pretty-printed.
#include <filesystem>

#include <nlohmann/json.hpp>

namespace pfslam {

void writeJsonReport(const std::filesystem::path& file, const nlohmann::json& report);

}  // namespace pfslam
