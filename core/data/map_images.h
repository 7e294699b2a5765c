#pragma once
// Map images: immutable copies of an occupancy grid (log-odds) and of a texture map,
// as engines hand them to views and exporters. They live in data/, the lowest layer
// that mapping, texture, eval and io share (DESIGN.md, layering); slam/snapshot.h
// bundles them into a Snapshot.
#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

namespace pfslam {

// Occupancy grid copy: log-odds per cell, row-major, row 0 at world y = originY,
// column 0 at world x = originX (cell corners), `resolution` metres per cell.
struct GridImage {
  double originX = 0.0;
  double originY = 0.0;
  double resolution = 0.05;
  int width = 0;
  int height = 0;
  std::vector<float> logOdds;
  // Occupancy probability thresholds used for the thresholded view and map export.
  double occupiedThreshold = 0.65;
  double freeThreshold = 0.35;

  float at(int col, int row) const { return logOdds[static_cast<std::size_t>(row) * width + col]; }
};

// Texture map: CV_8UC3 BGR, same geometry as the GridImage it was built with;
// `observed` CV_8UC1 is 255 where a colour was written.
struct TextureImage {
  double originX = 0.0;
  double originY = 0.0;
  double resolution = 0.05;
  cv::Mat colour;
  cv::Mat observed;
};

}  // namespace pfslam
