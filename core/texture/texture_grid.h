#pragma once
// TextureGrid: one floor colour per cell of a growing 2D grid (reports 002, 004: the
// texture map m_c holds an RGB value per occupancy-grid cell). Cells lie on the lattice
// x = k·resolution, y = l·resolution (k, l integers), the occupancy grid's, so the two
// overlay cell for cell. Cell (col, row) covers [originX + col·res, originX + (col+1)·res)
// × [originY + row·res, ...); rows grow with +y, columns with +x (GridImage layout).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>

#include <opencv2/core.hpp>

#include "data/map_images.h"
#include "texture/texture_options.h"

namespace pfslam {

class TextureGrid {
 public:
  TextureGrid(double resolution, TextureOptions::Blend blend, double growMargin);

  // Grows the grid (by whole cells, plus the grow margin) so that it covers the world
  // rectangle [xMin, xMax] × [yMin, yMax] (metres). Existing colours keep their cells.
  void cover(double xMin, double yMin, double xMax, double yMax);
  // Starts a new frame: cells written after this are counted once by cellsWritten().
  void beginFrame();
  // Blends one BGR sample into the cell holding world point (x, y), which must be
  // covered: running mean (mean += (c − mean)/n) or latest sample wins.
  void add(double x, double y, const cv::Vec3b& bgr);
  // Distinct cells written since beginFrame().
  std::size_t cellsWritten() const { return cellsWritten_; }

  bool empty() const { return width_ == 0; }
  int width() const { return width_; }
  int height() const { return height_; }
  double originX() const { return static_cast<double>(col0_) * res_; }
  double originY() const { return static_cast<double>(row0_) * res_; }
  // Samples blended into cell (col, row) so far.
  int samples(int col, int row) const { return count_.at<int>(row, col); }

  // An immutable copy: colour CV_8UC3 BGR (black where unobserved), observed CV_8UC1.
  std::shared_ptr<const TextureImage> image() const;

 private:
  double res_;
  TextureOptions::Blend blend_;
  double margin_;
  std::int64_t col0_ = 0, row0_ = 0;  // lattice index of cell (0, 0)
  int width_ = 0, height_ = 0;
  cv::Mat mean_;   // CV_32FC3: blended BGR per cell
  cv::Mat count_;  // CV_32SC1: samples per cell
  cv::Mat stamp_;  // CV_32SC1: last frame that wrote the cell
  int frame_ = 0;
  std::size_t cellsWritten_ = 0;
};

inline void TextureGrid::add(double x, double y, const cv::Vec3b& bgr) {
  const int col = static_cast<int>(static_cast<std::int64_t>(std::floor(x / res_)) - col0_);
  const int row = static_cast<int>(static_cast<std::int64_t>(std::floor(y / res_)) - row0_);
  if (col < 0 || row < 0 || col >= width_ || row >= height_) return;  // not covered
  int& n = count_.at<int>(row, col);
  cv::Vec3f& m = mean_.at<cv::Vec3f>(row, col);
  ++n;
  if (blend_ == TextureOptions::Blend::Latest || n == 1) {
    m = cv::Vec3f(bgr[0], bgr[1], bgr[2]);
  } else {
    const float w = 1.0F / static_cast<float>(n);
    for (int c = 0; c < 3; ++c) m[c] += (static_cast<float>(bgr[c]) - m[c]) * w;
  }
  int& s = stamp_.at<int>(row, col);
  if (s != frame_) {
    s = frame_;
    ++cellsWritten_;
  }
}

}  // namespace pfslam
