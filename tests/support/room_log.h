#pragma once
// A small CARMEN log written by GUI tests: a robot driving down a 10 m × 6 m room along
// y = 3 m, one 1° SICK-like scan (180 beams, exact wall ranges) and one odometry record
// per scan, 0.1 s apart, and a .relations file beside it (relations between scans 10
// apart). Deterministic: two runs over it give the same map.
#include <filesystem>
#include <string>

namespace pfslam::test {

// Writes <dir>/<stem>.clf and <dir>/<stem>.relations; returns the .clf path.
std::filesystem::path writeRoomLog(const std::filesystem::path& dir, const std::string& stem,
                                   int scans = 200, double step = 0.03);

}  // namespace pfslam::test
