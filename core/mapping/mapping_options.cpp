#include "mapping/mapping_options.h"

namespace pfslam {
namespace {

const OptionBounds kProbability{0.0, 1.0, true, true};

void addGridRows(OptionTable<MappingOptions>& t) {
  using M = MappingOptions;
  t.add("resolution", &M::resolution, "m", closedRange(M::kMinResolution, M::kMaxResolution),
        "Side of one grid cell");
  t.add("initialSize", &M::initialSize, "m", closedRange(M::kMinResolution, M::kMaxSide),
        "Side of the square grid at the start (at least one cell)");
  t.add("growMargin", &M::growMargin, "m", closedRange(0, M::kMaxSide),
        "Added beyond what must fit when the grid grows");
  t.add("logOddsHit", &M::logOddsHit, "", positive(),
        "Log-odds added at a beam's end cell (log 4: p(hit | occupied) = 0.8)");
  t.add("logOddsMiss", &M::logOddsMiss, "", nonNegative(),
        "Log-odds subtracted from each cell a beam traverses");
  t.add("logOddsMin", &M::logOddsMin, "", unbounded(), "Lower clamp of a cell's log-odds (< 0)");
  t.add("logOddsMax", &M::logOddsMax, "", unbounded(), "Upper clamp of a cell's log-odds (> 0)");
  t.add("occupiedThreshold", &M::occupiedThreshold, "", kProbability,
        "Probability above which a cell is occupied (thresholded view, exported map)");
  t.add("freeThreshold", &M::freeThreshold, "", kProbability,
        "Probability below which a cell is free (between the two: unknown)");
  t.add("hitGuardCells", &M::hitGuardCells, "cells", closedRange(0, M::kMaxHitGuardCells),
        "A beam's miss spares occupied cells this close before its endpoint (0 = none)");
  t.add("updateDistance", &M::updateDistance, "m", nonNegative(),
        "Integrate a scan only after this much travel since the last one (0 = off)");
  t.add("updateAngle", &M::updateAngle, "rad", nonNegative(),
        "… or after turning this much (0 = off; both 0 = every scan)");
}

}  // namespace

const OptionTable<MappingOptions>& mappingOptionTable() {
  static const OptionTable<MappingOptions> table = [] {
    OptionTable<MappingOptions> t;
    addGridRows(t);
    t.check([](const MappingOptions& o, const OptionFail& fail) {
      if (!(o.initialSize >= o.resolution))
        fail("initialSize", "expected at least resolution (" + optionNumberText(o.resolution) +
                                " m), got " + optionNumberText(o.initialSize));
      if (!(o.logOddsMin < 0.0 && o.logOddsMax > 0.0))
        fail("logOddsMin", "expected logOddsMin < 0 < logOddsMax");
      if (!(o.freeThreshold <= o.occupiedThreshold))
        fail("occupiedThreshold", "expected 0 < freeThreshold <= occupiedThreshold < 1");
    });
    return t;
  }();
  return table;
}

const OptionTable<ScanOptions>& scanOptionTable() {
  static const OptionTable<ScanOptions> table = [] {
    using S = ScanOptions;
    OptionTable<S> t;
    t.add("minRange", &S::minRange, "m", nonNegative(), "Shorter returns are dropped");
    t.add("maxRange", &S::maxRange, "m", positive(),
          "Returns at or beyond are \"no return\" (also the scan's own maximum)");
    t.add("beamStride", &S::beamStride, "", closedRange(1, S::kMaxBeamStride),
          "Use every n-th beam (decimation)");
    t.add("noReturnClearDistance", &S::noReturnClearDistance, "m", nonNegative(),
          "Beams without a return clear free space up to this distance (0 = skip them)");
    t.add("removeGround", &S::removeGround, "", unbounded(),
          "Humanoid head (THOR): drop points at or below groundHeight after head pitch/yaw");
    t.add("groundHeight", &S::groundHeight, "m", unbounded(),
          "World height at or below which removeGround drops a point");
    t.check([](const ScanOptions& o, const OptionFail& fail) {
      if (!(o.maxRange > o.minRange)) fail("maxRange", "expected maxRange > minRange");
    });
    return t;
  }();
  return table;
}

nlohmann::json toJson(const MappingOptions& o) {
  return mappingOptionTable().toJson(o);
}
nlohmann::json toJson(const ScanOptions& o) {
  return scanOptionTable().toJson(o);
}

}  // namespace pfslam
