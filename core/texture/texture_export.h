#pragma once
// Texture map export: a PNG in the map.pgm orientation (top row = largest world y, as ROS
// map_server images), 8-bit BGRA with alpha 0 where no colour was observed, written
// atomically.
#include <filesystem>

#include <opencv2/core.hpp>

#include "data/map_images.h"

namespace pfslam {

// The export image: CV_8UC4, rows flipped so that row 0 is the grid's last row.
cv::Mat textureToBgra(const TextureImage& texture);
// Throws Error when the file cannot be written (an existing file is left untouched).
void writeTexturePng(const std::filesystem::path& file, const TextureImage& texture);

}  // namespace pfslam
