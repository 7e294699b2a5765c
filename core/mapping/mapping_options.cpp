#include "mapping/mapping_options.h"

#include "common/json_fields.h"

namespace pfslam {

void parseMappingOptions(JsonFields& f, MappingOptions& o) {
  f.read("resolution", o.resolution);
  f.read("initialSize", o.initialSize);
  f.read("growMargin", o.growMargin);
  f.read("logOddsHit", o.logOddsHit);
  f.read("logOddsMiss", o.logOddsMiss);
  f.read("logOddsMin", o.logOddsMin);
  f.read("logOddsMax", o.logOddsMax);
  f.read("occupiedThreshold", o.occupiedThreshold);
  f.read("freeThreshold", o.freeThreshold);
  f.read("updateDistance", o.updateDistance);
  f.read("updateAngle", o.updateAngle);
  f.requireNonNegative("updateDistance", o.updateDistance);
  f.requireNonNegative("updateAngle", o.updateAngle);
  f.requireRange("resolution", o.resolution, MappingOptions::kMinResolution,
                 MappingOptions::kMaxResolution);
  f.requireRange("initialSize", o.initialSize, o.resolution, MappingOptions::kMaxSide);
  f.requireRange("growMargin", o.growMargin, 0.0, MappingOptions::kMaxSide);
  if (!(o.logOddsMin < 0.0 && o.logOddsMax > 0.0))
    f.fail("logOddsMin", "expected logOddsMin < 0 < logOddsMax");
  if (!(o.freeThreshold > 0.0 && o.freeThreshold <= o.occupiedThreshold &&
        o.occupiedThreshold < 1.0)) {
    f.fail("occupiedThreshold", "expected 0 < freeThreshold <= occupiedThreshold < 1");
  }
}

void parseScanOptions(JsonFields& f, ScanOptions& o) {
  f.read("minRange", o.minRange);
  f.read("maxRange", o.maxRange);
  f.read("beamStride", o.beamStride);
  f.read("noReturnClearDistance", o.noReturnClearDistance);
  f.read("removeGround", o.removeGround);
  f.read("groundHeight", o.groundHeight);
  if (!(o.maxRange > o.minRange)) f.fail("maxRange", "expected maxRange > minRange");
  f.requireRange("beamStride", o.beamStride, 1, ScanOptions::kMaxBeamStride);
  f.requireNonNegative("noReturnClearDistance", o.noReturnClearDistance);
}

nlohmann::json toJson(const MappingOptions& o) {
  return {{"resolution", o.resolution},       {"initialSize", o.initialSize},
          {"growMargin", o.growMargin},       {"logOddsHit", o.logOddsHit},
          {"logOddsMiss", o.logOddsMiss},     {"logOddsMin", o.logOddsMin},
          {"logOddsMax", o.logOddsMax},       {"occupiedThreshold", o.occupiedThreshold},
          {"freeThreshold", o.freeThreshold}, {"updateDistance", o.updateDistance},
          {"updateAngle", o.updateAngle}};
}

nlohmann::json toJson(const ScanOptions& o) {
  return {{"minRange", o.minRange},         {"maxRange", o.maxRange},
          {"beamStride", o.beamStride},     {"noReturnClearDistance", o.noReturnClearDistance},
          {"removeGround", o.removeGround}, {"groundHeight", o.groundHeight}};
}

}  // namespace pfslam
