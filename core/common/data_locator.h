#pragma once
// Locates the benchmark datasets (../shared/data/README.md): PFSLAM_DATA, else the
// folder ../shared/data beside the project. PFSLAM_REQUIRE_DATA=1 makes absence fatal
// for tests (CI), otherwise data tests skip.
#include <filesystem>
#include <optional>
#include <string>

namespace pfslam {

// The data root: $PFSLAM_DATA if set, else <project>/../shared/data.
std::filesystem::path dataRoot();

// Path of `relative` under dataRoot() if that file or folder exists.
std::optional<std::filesystem::path> findDataFile(const std::string& relative);

// True when PFSLAM_REQUIRE_DATA is set to a non-empty value other than "0".
bool dataRequired();

}  // namespace pfslam
