#include "slam/rbpf_options.h"

#include <cmath>

#include "common/json_fields.h"
#include "mapping/mapping_options.h"

namespace pfslam {
namespace {

float logit(double p) {
  return static_cast<float>(std::log(p / (1.0 - p)));
}

void parseMatch(JsonFields& f, ScanRefinerOptions& m) {
  f.read("searchHalfCells", m.searchHalfCells);
  f.read("searchStep", m.searchStep);
  f.read("searchYawHalfSteps", m.searchYawHalfSteps);
  f.read("searchYawStep", m.searchYawStep);
  f.read("iterations", m.iterations);
  f.read("matchBeamStride", m.beamStride);
  f.read("minMatchedFraction", m.minMatchedFraction);
  if (m.searchHalfCells < 0 || m.searchHalfCells > 20)
    f.fail("searchHalfCells", "expected an integer in [0, 20]");
  if (m.searchYawHalfSteps < 0 || m.searchYawHalfSteps > 20)
    f.fail("searchYawHalfSteps", "expected an integer in [0, 20]");
  f.requirePositive("searchStep", m.searchStep);
  f.requireNonNegative("searchYawStep", m.searchYawStep);
  f.requireRange("iterations", m.iterations, 0, 1000);
  f.requireRange("matchBeamStride", m.beamStride, 1, ScanOptions::kMaxBeamStride);
  if (!(m.minMatchedFraction >= 0.0 && m.minMatchedFraction <= 1.0))
    f.fail("minMatchedFraction", "expected a number in [0, 1]");
}

void parseWide(JsonFields& f, RbpfOptions& o) {
  f.read("wideMatch", o.wideMatch);
  f.read("wideMatchBelow", o.wideMatchBelow);
  f.read("wideMinScore", o.wideMinScore);
  f.read("wideLinearWindow", o.wide.linearWindow);
  f.read("wideAngularWindow", o.wide.angularWindow);
  f.read("wideAngularStep", o.wide.angularStep);
  if (!(o.wideMatchBelow >= 0.0 && o.wideMatchBelow <= 1.0))
    f.fail("wideMatchBelow", "expected a number in [0, 1]");
  if (!(o.wideMinScore >= 0.0 && o.wideMinScore <= 1.0))
    f.fail("wideMinScore", "expected a number in [0, 1]");
  if (!(o.wide.linearWindow > 0.0 && o.wide.linearWindow <= 5.0))
    f.fail("wideLinearWindow", "expected metres in (0, 5]");
  if (!(o.wide.angularWindow > 0.0 && o.wide.angularWindow <= 3.1416))
    f.fail("wideAngularWindow", "expected radians in (0, pi]");
  f.requireNonNegative("wideAngularStep", o.wide.angularStep);
}

}  // namespace

TiledGridParams RbpfOptions::gridParams() const {
  TiledGridParams p;
  p.resolution = resolution;
  p.logOddsHit = static_cast<float>(logOddsHit);
  p.logOddsMiss = static_cast<float>(logOddsMiss);
  p.logOddsMin = static_cast<float>(logOddsMin);
  p.logOddsMax = static_cast<float>(logOddsMax);
  p.occupiedLogOdds = logit(occupiedThreshold);
  p.maxDistance = maxDistance;
  return p;
}

void parseRbpfOptions(JsonFields& f, RbpfOptions& o) {
  f.read("particles", o.particles);
  f.read("linearUpdate", o.linearUpdate);
  f.read("angularUpdate", o.angularUpdate);
  f.read("temporalUpdate", o.temporalUpdate);
  f.read("maxTurnRate", o.maxTurnRate);
  f.requireNonNegative("temporalUpdate", o.temporalUpdate);
  f.requireNonNegative("maxTurnRate", o.maxTurnRate);
  f.read("resampleThreshold", o.resampleThreshold);
  f.read("refineIntermediate", o.refineIntermediate);
  f.read("resolution", o.resolution);
  f.read("maxUrange", o.maxUrange);
  f.read("logOddsHit", o.logOddsHit);
  f.read("logOddsMiss", o.logOddsMiss);
  f.read("logOddsMin", o.logOddsMin);
  f.read("logOddsMax", o.logOddsMax);
  f.read("occupiedThreshold", o.occupiedThreshold);
  f.read("freeThreshold", o.freeThreshold);
  f.read("sigma", o.sigma);
  f.read("maxDistance", o.maxDistance);
  parseMatch(f, o.match);
  f.read("matchPriorGain", o.matchPriorGain);
  f.requireNonNegative("matchPriorGain", o.matchPriorGain);
  parseWide(f, o);
  f.read("sampleHalfSteps", o.sampleHalfSteps);
  f.read("sampleStepXY", o.sampleStepXY);
  f.read("sampleStepTheta", o.sampleStepTheta);
  f.read("minSigmaXY", o.minSigmaXY);
  f.read("minSigmaTheta", o.minSigmaTheta);
  f.read("hessianCovariance", o.hessianCovariance);
  for (auto [key, value] : {std::pair{"srr", &o.srr},
                            {"srt", &o.srt},
                            {"str", &o.str},
                            {"stt", &o.stt},
                            {"sigmaXY0", &o.sigmaXY0},
                            {"sigmaTheta0", &o.sigmaTheta0}}) {
    f.read(key, *value);
    f.requireNonNegative(key, *value);
  }
  f.read("weightGain", o.weightGain);
  if (o.particles < 1 || o.particles > 10000)
    f.fail("particles", "expected an integer in [1, 10000]");
  f.requireNonNegative("linearUpdate", o.linearUpdate);
  f.requireNonNegative("angularUpdate", o.angularUpdate);
  if (!(o.resampleThreshold >= 0.0 && o.resampleThreshold <= 1.0))
    f.fail("resampleThreshold", "expected a number in [0, 1]");
  f.requireRange("resolution", o.resolution, MappingOptions::kMinResolution,
                 MappingOptions::kMaxResolution);
  f.requireRange("maxUrange", o.maxUrange, 1e-3, MappingOptions::kMaxSide);
  f.requirePositive("logOddsHit", o.logOddsHit);
  f.requireNonNegative("logOddsMiss", o.logOddsMiss);
  if (!(o.logOddsMin < 0.0 && o.logOddsMax > 0.0))
    f.fail("logOddsMin", "expected logOddsMin < 0 < logOddsMax");
  if (!(o.occupiedThreshold > 0.5 && o.occupiedThreshold < 1.0))
    f.fail("occupiedThreshold", "expected a number in (0.5, 1)");
  if (!(o.freeThreshold > 0.0 && o.freeThreshold < 0.5))
    f.fail("freeThreshold", "expected a number in (0, 0.5)");
  f.requirePositive("sigma", o.sigma);
  if (!(o.maxDistance >= o.resolution && o.maxDistance <= 15.0 * o.resolution))
    f.fail("maxDistance", "expected a number in [resolution, 15·resolution]");
  if (o.sampleHalfSteps < 0 || o.sampleHalfSteps > 5)
    f.fail("sampleHalfSteps", "expected an integer in [0, 5]");
  f.requirePositive("sampleStepXY", o.sampleStepXY);
  f.requirePositive("sampleStepTheta", o.sampleStepTheta);
  f.requirePositive("minSigmaXY", o.minSigmaXY);
  f.requirePositive("minSigmaTheta", o.minSigmaTheta);
  f.requireNonNegative("weightGain", o.weightGain);
}

nlohmann::json toJson(const RbpfOptions& o) {
  const ScanRefinerOptions& m = o.match;
  return {{"particles", o.particles},
          {"linearUpdate", o.linearUpdate},
          {"angularUpdate", o.angularUpdate},
          {"temporalUpdate", o.temporalUpdate},
          {"maxTurnRate", o.maxTurnRate},
          {"resampleThreshold", o.resampleThreshold},
          {"refineIntermediate", o.refineIntermediate},
          {"resolution", o.resolution},
          {"maxUrange", o.maxUrange},
          {"logOddsHit", o.logOddsHit},
          {"logOddsMiss", o.logOddsMiss},
          {"logOddsMin", o.logOddsMin},
          {"logOddsMax", o.logOddsMax},
          {"occupiedThreshold", o.occupiedThreshold},
          {"freeThreshold", o.freeThreshold},
          {"sigma", o.sigma},
          {"maxDistance", o.maxDistance},
          {"searchHalfCells", m.searchHalfCells},
          {"searchStep", m.searchStep},
          {"searchYawHalfSteps", m.searchYawHalfSteps},
          {"searchYawStep", m.searchYawStep},
          {"iterations", m.iterations},
          {"matchBeamStride", m.beamStride},
          {"minMatchedFraction", m.minMatchedFraction},
          {"matchPriorGain", o.matchPriorGain},
          {"wideMatch", o.wideMatch},
          {"wideMatchBelow", o.wideMatchBelow},
          {"wideMinScore", o.wideMinScore},
          {"wideLinearWindow", o.wide.linearWindow},
          {"wideAngularWindow", o.wide.angularWindow},
          {"wideAngularStep", o.wide.angularStep},
          {"sampleHalfSteps", o.sampleHalfSteps},
          {"sampleStepXY", o.sampleStepXY},
          {"sampleStepTheta", o.sampleStepTheta},
          {"minSigmaXY", o.minSigmaXY},
          {"minSigmaTheta", o.minSigmaTheta},
          {"hessianCovariance", o.hessianCovariance},
          {"srr", o.srr},
          {"srt", o.srt},
          {"str", o.str},
          {"stt", o.stt},
          {"sigmaXY0", o.sigmaXY0},
          {"sigmaTheta0", o.sigmaTheta0},
          {"weightGain", o.weightGain}};
}

}  // namespace pfslam
