#pragma once
// Angle helpers. All angles in radians.
#include <cmath>
#include <numbers>

namespace pfslam {

// Wraps an angle to (-pi, pi].
inline double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

inline constexpr double degToRad(double d) { return d * std::numbers::pi / 180.0; }
inline constexpr double radToDeg(double r) { return r * 180.0 / std::numbers::pi; }

}  // namespace pfslam
