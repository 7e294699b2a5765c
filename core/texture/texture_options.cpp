#include "texture/texture_options.h"

#include <nlohmann/json.hpp>

#include "common/json_fields.h"

namespace pfslam {
namespace {

void validate(JsonFields& f, const TextureOptions& o) {
  if (!(o.floorHeightMin < o.floorHeightMax)) {
    f.fail("floorHeightMin", "expected floorHeightMin < floorHeightMax (metres)");
  }
  if (!(o.minDepth >= 0.0 && o.minDepth < o.maxDepth)) {
    f.fail("minDepth", "expected 0 <= minDepth < maxDepth (metres)");
  }
  if (o.pixelStride < 1) f.fail("pixelStride", "expected an integer >= 1");
  if (!(o.stereoScale > 0.0 && o.stereoScale <= 1.0)) {
    f.fail("stereoScale", "expected a number in (0, 1]");
  }
  if (o.stereoNumDisparities < 16 || o.stereoNumDisparities % 16 != 0) {
    f.fail("stereoNumDisparities", "expected a positive multiple of 16");
  }
  if (o.stereoBlockSize < 1 || o.stereoBlockSize % 2 == 0) {
    f.fail("stereoBlockSize", "expected an odd integer >= 1");
  }
  if (o.stereoMatcher == TextureOptions::StereoMatcher::Bm && o.stereoBlockSize < 5) {
    f.fail("stereoBlockSize", "expected an odd integer >= 5 for the block matcher");
  }
  if (!(o.growMargin >= 0.0)) f.fail("growMargin", "expected a non-negative number (metres)");
}

}  // namespace

void parseTextureOptions(JsonFields& f, TextureOptions& o) {
  using Blend = TextureOptions::Blend;
  using Matcher = TextureOptions::StereoMatcher;
  f.read("enabled", o.enabled);
  f.read("floorHeightMax", o.floorHeightMax);
  f.read("floorHeightMin", o.floorHeightMin);
  f.read("maxDepth", o.maxDepth);
  f.read("minDepth", o.minDepth);
  f.readEnum("blend", o.blend, {{"runningMean", Blend::RunningMean}, {"latest", Blend::Latest}});
  f.readEnum("stereoMatcher", o.stereoMatcher, {{"sgbm", Matcher::Sgbm}, {"bm", Matcher::Bm}});
  f.read("pixelStride", o.pixelStride);
  f.read("stereoScale", o.stereoScale);
  f.read("stereoNumDisparities", o.stereoNumDisparities);
  f.read("stereoBlockSize", o.stereoBlockSize);
  f.read("growMargin", o.growMargin);
  validate(f, o);
}

nlohmann::json toJson(const TextureOptions& o) {
  return {{"enabled", o.enabled},
          {"floorHeightMax", o.floorHeightMax},
          {"floorHeightMin", o.floorHeightMin},
          {"maxDepth", o.maxDepth},
          {"minDepth", o.minDepth},
          {"blend", o.blend == TextureOptions::Blend::Latest ? "latest" : "runningMean"},
          {"stereoMatcher", o.stereoMatcher == TextureOptions::StereoMatcher::Bm ? "bm" : "sgbm"},
          {"pixelStride", o.pixelStride},
          {"stereoScale", o.stereoScale},
          {"stereoNumDisparities", o.stereoNumDisparities},
          {"stereoBlockSize", o.stereoBlockSize},
          {"growMargin", o.growMargin}};
}

}  // namespace pfslam
