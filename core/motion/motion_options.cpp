#include "motion/motion_options.h"

#include "common/json_fields.h"

namespace pfslam {

void parseMotionOptions(JsonFields& f, MotionOptions& o) {
  const std::pair<const char*, double*> fields[] = {
      {"sigmaX", &o.sigmaX},
      {"sigmaY", &o.sigmaY},
      {"sigmaTheta", &o.sigmaTheta},
      {"alpha1", &o.alpha1},
      {"alpha2", &o.alpha2},
      {"alpha3", &o.alpha3},
      {"alpha4", &o.alpha4},
      {"stationaryTranslation", &o.stationaryTranslation},
      {"stationaryRotation", &o.stationaryRotation}};
  for (const auto& [key, value] : fields) {
    f.read(key, *value);
    f.requireNonNegative(key, *value);
  }
}

nlohmann::json toJson(const MotionOptions& o) {
  return {{"sigmaX", o.sigmaX},
          {"sigmaY", o.sigmaY},
          {"sigmaTheta", o.sigmaTheta},
          {"alpha1", o.alpha1},
          {"alpha2", o.alpha2},
          {"alpha3", o.alpha3},
          {"alpha4", o.alpha4},
          {"stationaryTranslation", o.stationaryTranslation},
          {"stationaryRotation", o.stationaryRotation}};
}

}  // namespace pfslam
