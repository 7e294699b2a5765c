#pragma once
// One entry of a map legend (the in-view legend box and the figure legend beside it).
#include <string>

#include "scene/scene_options.h"

namespace pfslam {

enum class LegendSymbol { Line, Dot, Dart };

struct LegendEntry {
  std::string label;
  LegendSymbol symbol = LegendSymbol::Line;
  Rgb colour{0.0, 0.0, 0.0};
};

}  // namespace pfslam
