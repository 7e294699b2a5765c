#include "slam/rbpf_options.h"

#include <cmath>

#include "observation/wide_match_options.h"

namespace pfslam {
namespace {

float logit(double p) {
  return static_cast<float>(std::log(p / (1.0 - p)));
}

// The nested components as rbpf uses them: the filter (the skeleton shared with "pf",
// filter/particle_filter.h) with at most 10,000 particles (each holds a map); the grid
// without the dense grid's size keys; the odometry noise as GMapping's linear model.
NestRule filterRule() {
  return {{"particles", "resampleRatio", "resampler"}, 0, [](OptionInfo& i) {
            if (i.key == "filter.particles") i.bounds = closedRange(1, 10000);
          }};
}
NestRule mappingRule() {
  return {
      {"resolution", "logOddsHit", "logOddsMiss", "logOddsMin", "logOddsMax", "occupiedThreshold",
       "freeThreshold", "hitGuardCells", "updateDistance", "updateAngle"},
      0,
      [](OptionInfo& i) {
        if (i.key == "mapping.updateDistance")
          i.help =
              "The filter updates once the odometry travelled this far [linearUpdate] (0 = off)";
        if (i.key == "mapping.updateAngle")
          i.help =
              "… or turned this much since the last update [angularUpdate] (0 = off; both 0 = "
              "every "
              "scan)";
      }};
}
NestRule motionRule() {
  return {{"sigmaX", "sigmaTheta", "alpha1", "alpha2", "alpha3", "alpha4"}, 0, [](OptionInfo& i) {
            const std::string k = i.key.substr(i.key.find('.') + 1);
            if (k == "sigmaX") i.help = "Position noise σ_xy at zero motion, both axes [sigmaXY0]";
            if (k == "sigmaTheta") i.help = "Heading noise σ_θ at zero motion";
            if (k == "alpha1") i.unit = "rad/rad", i.help = "σ_θ per radian turned [stt]";
            if (k == "alpha2") i.unit = "rad/m", i.help = "σ_θ per metre travelled [str]";
            if (k == "alpha3") i.unit = "m/m", i.help = "σ_xy per metre travelled [srr]";
            if (k == "alpha4") i.unit = "m/rad", i.help = "σ_xy per radian turned [srt]";
          }};
}

void addMatchRows(OptionTable<RbpfOptions>& t) {
  const auto m = [](auto member) {
    return [member](auto& o) -> auto& {
      return o.match.*member;
    };
  };
  using S = ScanRefinerOptions;
  t.add("searchHalfCells", m(&S::searchHalfCells), "steps", closedRange(0, 20),
        "Correlative search: translations −k … k steps per axis [kernelSize]");
  t.add("searchStep", m(&S::searchStep), "m", positive(), "Translation step [lstep]");
  t.add("searchYawHalfSteps", m(&S::searchYawHalfSteps), "steps", closedRange(0, 20),
        "Yaw offsets −j … j");
  t.add("searchYawStep", m(&S::searchYawStep), "rad", nonNegative(), "Yaw step [astep]");
  t.add("iterations", m(&S::iterations), "", closedRange(0, 1000),
        "Gauss–Newton iterations at most");
  t.add("matchBeamStride", m(&S::beamStride), "", closedRange(1, ScanOptions::kMaxBeamStride),
        "Use every n-th endpoint for matching");
  t.add("minMatchedFraction", m(&S::minMatchedFraction), "", closedRange(0, 1),
        "A match explaining fewer endpoints falls back to odometry");
}

void addProposalRows(OptionTable<RbpfOptions>& t) {
  using R = RbpfOptions;
  t.add("sampleHalfSteps", &R::sampleHalfSteps, "steps", closedRange(0, 5),
        "Improved proposal: poses on a (2k+1)³ lattice around the match");
  t.add("sampleStepXY", &R::sampleStepXY, "m", positive(), "Lattice step in x, y [llsamplestep]");
  t.add("sampleStepTheta", &R::sampleStepTheta, "rad", positive(),
        "Lattice step in yaw [lasamplestep]");
  t.add("minSigmaXY", &R::minSigmaXY, "m", positive(), "Smallest σ of the fitted Gaussian in x, y");
  t.add("minSigmaTheta", &R::minSigmaTheta, "rad", positive(), "Smallest σ in yaw");
  t.add("hessianCovariance", &R::hessianCovariance, "", unbounded(),
        "Draw from (H + Σ_odo⁻¹)⁻¹ at the match instead of the lattice's spread");
  t.add("pathAtMean", &R::pathAtMean, "", unbounded(),
        "Report the proposal means μ as the path, not the drawn poses");
  t.add("weightGain", &R::weightGain, "", nonNegative(),
        "Log weights grow by this times log η, the proposal's normaliser [1/(ogain·N)]");
}

void addOwnRows(OptionTable<RbpfOptions>& t) {
  using R = RbpfOptions;
  t.add("temporalUpdate", &R::temporalUpdate, "s", nonNegative(),
        "Also update after this much time since the last update (0 = off)");
  t.add("maxTurnRate", &R::maxTurnRate, "rad/s", nonNegative(),
        "Also update at a scan turning faster than this (0 = off)");
  t.add("refineIntermediate", &R::refineIntermediate, "", unbounded(),
        "Scans between updates: refine their odometry pose on the best particle's map");
  t.add("maxUrange", &R::maxUrange, "m", closedRange(1e-3, MappingOptions::kMaxSide),
        "Beams up to this range are hits; longer ones only clear free space [maxUrange]");
  t.add("sigma", &R::sigma, "m", positive(), "Endpoint σ of the likelihood field [sigma]");
  t.add("maxDistance", &R::maxDistance, "m", positive(),
        "Truncation of the distance transform, in [resolution, 15·resolution]");
  t.add("matchPriorGain", &R::matchPriorGain, "", nonNegative(),
        "Weight of the odometry prior in scan matching (0 = none)");
  t.add("adaptivePrior", &R::adaptivePrior, "", unbounded(),
        "Scale the match's odometry prior up when odometry proves better than its model");
  t.add("adaptivePriorReference", &R::adaptivePriorReference, "σ²", positive(),
        "Mean squared match offset (in odometry σ, best-constrained axis) where the scale is 1");
  t.add("adaptivePriorMax", &R::adaptivePriorMax, "", closedRange(1, 100),
        "Largest scale of the adaptive odometry prior");
  t.add("adaptivePriorRate", &R::adaptivePriorRate, "", closedRange(1e-4, 1),
        "Weight of each update in the offsets' running mean");
}

}  // namespace

const OptionTable<RbpfOptions>& rbpfOptionTable() {
  static const OptionTable<RbpfOptions> table = [] {
    OptionTable<RbpfOptions> t;
    t.nest("filter", &RbpfOptions::filter, filterOptionTable(), filterRule());
    t.nest("mapping", &RbpfOptions::mapping, mappingOptionTable(), mappingRule());
    t.nest("motion", &RbpfOptions::motion, motionOptionTable(), motionRule());
    addOwnRows(t);
    addMatchRows(t);
    addWideMatchRows(t);
    t.add("wideMaxSigmas", &RbpfOptions::wideMaxSigmas, "σ", nonNegative(),
          "A wide match farther than this many odometry σ from the prediction must explain "
          "more than wideFarFraction (0 = no bound)");
    t.add("wideFarFraction", &RbpfOptions::wideFarFraction, "", closedRange(0, 1),
          "… of the endpoints, on or next to the map (1 = never taken)");
    addOldMapRows(t);
    addProposalRows(t);
    t.check([](const RbpfOptions& o, const OptionFail& fail) {
      const double r = o.mapping.resolution;
      if (!(o.maxDistance >= r && o.maxDistance <= 15.0 * r))
        fail("maxDistance", "expected a number in [resolution, 15·resolution]");
    });
    return t;
  }();
  return table;
}

TiledGridParams RbpfOptions::gridParams() const {
  TiledGridParams p;
  p.resolution = mapping.resolution;
  p.logOddsHit = static_cast<float>(mapping.logOddsHit);
  p.logOddsMiss = static_cast<float>(mapping.logOddsMiss);
  p.logOddsMin = static_cast<float>(mapping.logOddsMin);
  p.logOddsMax = static_cast<float>(mapping.logOddsMax);
  p.occupiedLogOdds = logit(mapping.occupiedThreshold);
  p.maxDistance = maxDistance;
  p.hitGuardCells = mapping.hitGuardCells;
  return p;
}

nlohmann::json toJson(const RbpfOptions& o) {
  return rbpfOptionTable().toJson(o);
}

}  // namespace pfslam
