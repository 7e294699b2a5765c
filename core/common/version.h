#pragma once
#include <string>

namespace pfslam {
// The project version from CMake (e.g. "0.1.0").
std::string versionString();
}  // namespace pfslam
