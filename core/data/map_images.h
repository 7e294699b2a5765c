#pragma once
// Map images: immutable copies of an occupancy grid (log-odds) and of a texture map,
// as engines hand them to views and exporters. They live in data/, the lowest layer
// that mapping, texture, eval and io share (DESIGN.md, layering); slam/snapshot.h
// bundles them into a Snapshot.
#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

namespace pfslam {

// Occupancy grid copy: log-odds per cell, row 0 at world y = originY, column 0 at world
// x = originX (cell corners), `resolution` metres per cell. The cells are held either
// dense (`logOdds`, row-major, width × height) or, for a sparse map, in square tiles
// (`tiles`: tileSide² floats each, row-major, nullptr where every cell is unknown, 0);
// at() reads either, dense() makes the dense form of either.
struct GridImage {
  using TileValues = std::vector<float>;
  double originX = 0.0;
  double originY = 0.0;
  double resolution = 0.05;
  int width = 0;
  int height = 0;
  std::vector<float> logOdds;  // dense form (empty when tiled)
  // Tiled form: tile (i, j) at tiles[j·tilesX + i] holds the cells of columns
  // tileCol0 + i·tileSide … + tileSide − 1 and the rows likewise (tileCol0, tileRow0 ≤ 0).
  int tileSide = 0;
  int tileCol0 = 0, tileRow0 = 0;
  int tilesX = 0, tilesY = 0;
  std::vector<std::shared_ptr<const TileValues>> tiles;
  // Occupancy probability thresholds used for the thresholded view and map export.
  double occupiedThreshold = 0.65;
  double freeThreshold = 0.35;

  bool tiled() const { return tileSide > 0; }
  float at(int col, int row) const {
    if (!tiled()) return logOdds[static_cast<std::size_t>(row) * width + col];
    const int x = col - tileCol0, y = row - tileRow0;
    const TileValues* t =
        tiles[static_cast<std::size_t>(y / tileSide) * tilesX + x / tileSide].get();
    return t ? (*t)[static_cast<std::size_t>(y % tileSide) * tileSide + x % tileSide] : 0.0F;
  }
  // Cells stored (width × height dense; allocated tiles × tileSide² tiled).
  std::size_t storedCells() const {
    if (!tiled()) return logOdds.size();
    std::size_t n = 0;
    for (const auto& t : tiles) n += t ? t->size() : 0;
    return n;
  }
  // The dense row-major log-odds (a copy of logOdds when dense).
  std::vector<float> dense() const {
    if (!tiled()) return logOdds;
    std::vector<float> out(static_cast<std::size_t>(width) * height, 0.0F);
    for (int j = 0; j < tilesY; ++j) {
      for (int i = 0; i < tilesX; ++i) {
        const TileValues* t = tiles[static_cast<std::size_t>(j) * tilesX + i].get();
        if (!t) continue;
        const int c0 = std::max(0, tileCol0 + i * tileSide);
        const int c1 = std::min(width, tileCol0 + (i + 1) * tileSide);
        for (int r = std::max(0, tileRow0 + j * tileSide);
             r < std::min(height, tileRow0 + (j + 1) * tileSide); ++r) {
          if (c1 <= c0) break;
          const std::size_t from =
              static_cast<std::size_t>(r - tileRow0 - j * tileSide) * tileSide +
              (c0 - tileCol0 - i * tileSide);
          std::copy_n(t->data() + from, c1 - c0, &out[static_cast<std::size_t>(r) * width + c0]);
        }
      }
    }
    return out;
  }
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
