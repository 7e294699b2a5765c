#include "motion/motion_options.h"

namespace pfslam {

const OptionTable<MotionOptions>& motionOptionTable() {
  static const OptionTable<MotionOptions> table = [] {
    using M = MotionOptions;
    OptionTable<M> t;
    const OptionBounds n = nonNegative();
    t.add("sigmaX", &M::sigmaX, "m", n, "Additive noise along the particle's heading, per motion");
    t.add("sigmaY", &M::sigmaY, "m", n, "Additive noise across the heading, per motion");
    t.add("sigmaTheta", &M::sigmaTheta, "rad", n, "Additive heading noise, per motion");
    t.add("alpha1", &M::alpha1, "rad²/rad²", n, "Rotation noise from rotation (Thrun 2005 §5.4)");
    t.add("alpha2", &M::alpha2, "rad²/m²", n, "Rotation noise from translation");
    t.add("alpha3", &M::alpha3, "m²/m²", n, "Translation noise from translation");
    t.add("alpha4", &M::alpha4, "m²/rad²", n, "Translation noise from rotation");
    t.add("stationaryTranslation", &M::stationaryTranslation, "m", n,
          "Increments below this and stationaryRotation are applied without noise");
    t.add("stationaryRotation", &M::stationaryRotation, "rad", n,
          "Rotation threshold of a stationary increment");
    t.add("directionTranslation", &M::directionTranslation, "m", n,
          "Increments shorter than this have no direction of travel (rot1 = 0, all turn in rot2)");
    return t;
  }();
  return table;
}

nlohmann::json toJson(const MotionOptions& o) {
  return motionOptionTable().toJson(o);
}

}  // namespace pfslam
