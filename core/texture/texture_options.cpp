#include "texture/texture_options.h"

namespace pfslam {
namespace {

void checkTexture(const TextureOptions& o, const OptionFail& fail) {
  if (!(o.floorHeightMin < o.floorHeightMax))
    fail("floorHeightMin", "expected floorHeightMin < floorHeightMax (metres)");
  if (!(o.minDepth < o.maxDepth)) fail("minDepth", "expected 0 <= minDepth < maxDepth (metres)");
  if (o.stereoNumDisparities % 16 != 0)
    fail("stereoNumDisparities", "expected a positive multiple of 16");
  if (o.stereoBlockSize % 2 == 0) fail("stereoBlockSize", "expected an odd integer >= 1");
  if (o.stereoMatcher == TextureOptions::StereoMatcher::Bm && o.stereoBlockSize < 5)
    fail("stereoBlockSize", "expected an odd integer >= 5 for the block matcher");
}

}  // namespace

const OptionTable<TextureOptions>& textureOptionTable() {
  static const OptionTable<TextureOptions> table = [] {
    using T = TextureOptions;
    OptionTable<T> t;
    t.add("enabled", &T::enabled, "", unbounded(), "Colour the floor cells from camera frames");
    t.add("floorHeightMax", &T::floorHeightMax, "m", unbounded(),
          "Points below this body height are floor");
    t.add("floorHeightMin", &T::floorHeightMin, "m", unbounded(),
          "Points below this body height are discarded as noise");
    t.add("maxDepth", &T::maxDepth, "m", unbounded(),
          "Farther points along the optical axis are discarded");
    t.add("minDepth", &T::minDepth, "m", nonNegative(),
          "Nearer points are discarded (Kinect minimum range)");
    t.choice("blend", &T::blend, {"runningMean", "latest"},
             "A cell's colour: the running mean of its samples or the latest one");
    t.choice("stereoMatcher", &T::stereoMatcher, {"sgbm", "bm"},
             "Stereo disparity: semi-global (cv::StereoSGBM) or block matching (cv::StereoBM)");
    t.add("pixelStride", &T::pixelStride, "px", closedRange(1, 1e6),
          "Use every n-th pixel in each direction");
    t.add("stereoScale", &T::stereoScale, "", openClosed(0, 1),
          "Rectified stereo images are scaled by this before matching");
    t.add("stereoNumDisparities", &T::stereoNumDisparities, "px", closedRange(16, 1e6),
          "Disparity search range in scaled pixels (a multiple of 16)");
    t.add("stereoBlockSize", &T::stereoBlockSize, "px", closedRange(1, 255),
          "Matching block size, odd (SGBM 1–11, BM 5–255)");
    t.add("growMargin", &T::growMargin, "m", nonNegative(),
          "Added around new points when the texture grid grows");
    t.check(checkTexture);
    return t;
  }();
  return table;
}

nlohmann::json toJson(const TextureOptions& o) {
  return textureOptionTable().toJson(o);
}

}  // namespace pfslam
