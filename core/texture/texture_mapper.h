#pragma once
// TextureMapper: colours floor cells of a texture grid from RGB-D (Kinect, ECE276A
// conventions) or stereo (KAIST) images seen from a body pose in the world frame.
// Method (reports 002, 004): disparity → depth → 3D points in the camera optical frame
// → body → world; keep points near the floor; colour from the matching RGB pixel;
// accumulate per cell (TextureGrid: running mean or latest).
#include <cstddef>
#include <memory>

#include "data/map_images.h"
#include "data/records.h"
#include "data/robot_model.h"
#include "geometry/pose2.h"
#include "texture/texture_options.h"

namespace pfslam {

class TextureMapper {
 public:
  TextureMapper(const TextureOptions& options, const RobotModel& robot);
  ~TextureMapper();
  TextureMapper(TextureMapper&&) noexcept;
  TextureMapper& operator=(TextureMapper&&) noexcept;

  // Projects one RGB-D frame seen from `bodyPose` (world frame) into the texture grid.
  // Returns the number of floor cells written. Throws DataError for unreadable images
  // or a robot model without depth-camera calibration.
  std::size_t integrateRgbd(const RgbdFrame& frame, const Pose2& bodyPose);
  // Same for one raw Bayer stereo pair (debayer, rectify, disparity, depth z = f·b/d).
  std::size_t integrateStereo(const StereoFrame& frame, const Pose2& bodyPose);

  // An immutable copy of the texture so far (null before anything was integrated).
  std::shared_ptr<const TextureImage> image() const;
  const TextureOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pfslam
