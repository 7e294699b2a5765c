#pragma once
// Texture-mapping options (reports 002, 004): which image points count as floor, how
// colours are blended per cell, and how stereo disparity is computed.
#include "common/option_schema.h"

namespace pfslam {

struct TextureOptions {
  bool enabled = true;
  // Metres per texture cell. Not a preset key: the SLAM engines set it to the occupancy
  // grid's resolution (mapping.resolution) so that texture and map share their cells.
  double resolution = 0.05;
  double floorHeightMax = 0.15;   // metres above ground (body z): points below are floor
  double floorHeightMin = -0.15;  // metres: points below are discarded as noise
  double maxDepth = 6.0;          // metres along the optical axis: farther points are discarded
  double minDepth = 0.4;          // metres: nearer points are discarded (Kinect minimum range)
  enum class Blend { RunningMean, Latest };
  Blend blend = Blend::RunningMean;
  enum class StereoMatcher { Sgbm, Bm };
  StereoMatcher stereoMatcher = StereoMatcher::Sgbm;
  int pixelStride = 2;  // use every n-th pixel in each direction
  // Stereo: images are rectified at full size, then scaled by stereoScale before
  // matching (0.5 halves 1280×560 to 640×280). Disparity search range and block size
  // are in pixels of the scaled image; numDisparities is a multiple of 16.
  double stereoScale = 0.5;
  int stereoNumDisparities = 64;
  int stereoBlockSize = 5;  // odd; SGBM 1..11, BM 5..255
  double growMargin = 5.0;  // metres added around new points when the grid grows
};

// The schema rows (keys relative to the "texture" object; resolution is not one of them).
const OptionTable<TextureOptions>& textureOptionTable();
nlohmann::json toJson(const TextureOptions& options);

}  // namespace pfslam
