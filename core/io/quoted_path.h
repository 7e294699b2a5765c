#pragma once
// "'<path>'" for error messages (built by appending: GCC 12 warns falsely on
// "literal" + std::string&& concatenations, -Wrestrict).
#include <filesystem>
#include <string>

namespace pfslam {

inline std::string quotedPath(const std::filesystem::path& p) {
  std::string s(1, '\'');
  s += p.string();
  s += '\'';
  return s;
}

}  // namespace pfslam
