#pragma once
// Occupancy map export in the ROS map_server format: an 8-bit binary PGM (P5) and a
// YAML file with image, resolution (m/cell), origin [x, y, yaw] (the lower-left pixel),
// negate, occupied_thresh and free_thresh. Pixel values encode the occupancy
// probability p as round(255·(1 − p)) (map_server: p = (255 − v)/255 with negate 0), so
// map_server's thresholds classify the cells exactly as the grid does. Image row 0 is
// the top of the map (largest y).
#include <filesystem>

#include "data/map_images.h"

namespace pfslam {

// Writes <pgm> and <yaml> atomically; the YAML names the PGM by file name.
void writeMap(const std::filesystem::path& pgm, const std::filesystem::path& yaml,
              const GridImage& grid);

// The PGM pixel of a log-odds value.
unsigned char mapPixel(float logOdds);

// Reads an 8-bit P5 PGM (as written by writeMap): width, height and row-major pixels,
// row 0 at the top. Throws DataError naming the file.
struct PgmImage {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> pixels;
};
PgmImage readPgm(const std::filesystem::path& file);

}  // namespace pfslam
