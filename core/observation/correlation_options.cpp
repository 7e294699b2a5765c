#include "observation/correlation_options.h"

#include "common/json_fields.h"

namespace pfslam {

void parseCorrelationOptions(JsonFields& f, CorrelationOptions& o) {
  f.read("windowHalfCells", o.windowHalfCells);
  f.read("yawOffsets", o.yawOffsets);
  f.read("yawStep", o.yawStep);
  f.readEnum("score", o.score,
             {{"binary", CorrelationScore::Binary},
              {"logOdds", CorrelationScore::LogOdds},
              {"smoothedBinary", CorrelationScore::SmoothedBinary}});
  f.read("temperature", o.temperature);
  f.read("shiftPenalty", o.shiftPenalty);
  f.read("yawPenalty", o.yawPenalty);
  f.read("subCellRefine", o.subCellRefine);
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
  if (o.windowHalfCells < 0 || o.windowHalfCells > 24)
    f.fail("windowHalfCells", "expected an integer in [0, 24]");
  f.requireRange("yawOffsets", o.yawOffsets, 1, CorrelationOptions::kMaxYawOffsets);
  f.requireNonNegative("yawStep", o.yawStep);
  f.requirePositive("temperature", o.temperature);
  f.requireNonNegative("shiftPenalty", o.shiftPenalty);
  f.requireNonNegative("yawPenalty", o.yawPenalty);
}

nlohmann::json toJson(const CorrelationOptions& o) {
  return {{"windowHalfCells", o.windowHalfCells},
          {"yawOffsets", o.yawOffsets},
          {"yawStep", o.yawStep},
          {"score", o.score == CorrelationScore::Binary    ? "binary"
                    : o.score == CorrelationScore::LogOdds ? "logOdds"
                                                           : "smoothedBinary"},
          {"temperature", o.temperature},
          {"shiftPenalty", o.shiftPenalty},
          {"yawPenalty", o.yawPenalty},
          {"subCellRefine", o.subCellRefine},
          {"wideMatch", o.wideMatch},
          {"wideMatchBelow", o.wideMatchBelow},
          {"wideMinScore", o.wideMinScore},
          {"wideLinearWindow", o.wide.linearWindow},
          {"wideAngularWindow", o.wide.angularWindow},
          {"wideAngularStep", o.wide.angularStep}};
}

}  // namespace pfslam
