#include "observation/correlation_options.h"

#include "observation/wide_match_options.h"

namespace pfslam {

const OptionTable<CorrelationOptions>& correlationOptionTable() {
  static const OptionTable<CorrelationOptions> table = [] {
    using C = CorrelationOptions;
    OptionTable<C> t;
    t.add("windowHalfCells", &C::windowHalfCells, "cells", closedRange(0, C::kMaxWindowHalfCells),
          "k: every shift of a (2k+1)×(2k+1) cell neighbourhood is tried (4: 9×9)");
    t.add("yawOffsets", &C::yawOffsets, "", closedRange(1, C::kMaxYawOffsets),
          "Number of headings tried, centred on the particle's own");
    t.add("yawStep", &C::yawStep, "rad", nonNegative(), "Angle between consecutive headings");
    t.choice("score", &C::score, {"binary", "logOdds", "smoothedBinary"},
             "Score of a shift: endpoints on occupied cells, their log-odds, or the smoothed "
             "binary map (2 on, 1 next to occupied)");
    t.add("temperature", &C::temperature, "score units", positive(),
          "Weights are multiplied by softmax(score / temperature)");
    t.add("shiftPenalty", &C::shiftPenalty, "per cell²", nonNegative(),
          "Motion prior: score − shiftPenalty·(dx² + dy²) (0 = the plain maximum)");
    t.add("yawPenalty", &C::yawPenalty, "per step²", nonNegative(),
          "Motion prior: score − yawPenalty·dyaw² (dyaw in yaw steps)");
    t.add("subCellRefine", &C::subCellRefine, "", unbounded(),
          "Move to the parabola-fitted peak of the best shift instead of the lattice point");
    t.add("degeneracyRatio", &C::degeneracyRatio, "", closedRange(0.0, 1.0),
          "Drop the shift along a direction whose score curvature is below this fraction of "
          "the other's (a corridor's axis; 0 = off)");
    addWideMatchRows(t);
    addOldMapRows(t);
    return t;
  }();
  return table;
}

nlohmann::json toJson(const CorrelationOptions& o) {
  return correlationOptionTable().toJson(o);
}

}  // namespace pfslam
