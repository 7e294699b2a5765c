#include "scene/run_overlay.h"

namespace pfslam {

Rgb runOverlayColour(bool b, std::size_t engineIndex) {
  static constexpr Rgb kA[] = {{0.42, 0.24, 0.60}, {0.74, 0.62, 0.86}};
  static constexpr Rgb kB[] = {{0.0, 0.50, 0.50}, {0.45, 0.80, 0.78}};
  const std::size_t i = engineIndex == 0 ? 0 : 1;
  return b ? kB[i] : kA[i];
}

}  // namespace pfslam
