#pragma once
// Wall time spent since a steady-clock instant, in milliseconds (the engines' step
// statistics: StepStats::predictMs, updateMs, ...).
#include <chrono>

namespace pfslam {

inline double elapsedMs(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace pfslam
