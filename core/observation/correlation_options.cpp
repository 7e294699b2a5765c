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
          {"subCellRefine", o.subCellRefine}};
}

}  // namespace pfslam
