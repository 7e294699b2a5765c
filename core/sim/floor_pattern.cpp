#include "sim/floor_pattern.h"

#include <cmath>
#include <cstdint>

namespace pfslam::sim {
namespace {

cv::Vec3b blend(const cv::Vec3b& a, const cv::Vec3b& b, double s) {
  cv::Vec3b c;
  for (int k = 0; k < 3; ++k) {
    c[k] = static_cast<unsigned char>(std::lround((1.0 - s) * a[k] + s * b[k]));
  }
  return c;
}

// Integer hash of a tile index pair, in [0, 1).
double hash01(std::int64_t i, std::int64_t j) {
  std::uint64_t h = static_cast<std::uint64_t>(i) * 0x9e3779b97f4a7c15ULL ^
                    static_cast<std::uint64_t>(j) * 0xc2b2ae3d27d4eb4fULL;
  h ^= h >> 29;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 32;
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

std::int64_t cellIndex(double v, double period) {
  return static_cast<std::int64_t>(std::floor(v / period));
}

// Square tiles of side `period` with 0.04 m grout lines (colour B) and a slight
// alternation of the tile colour.
cv::Vec3b tiles(const FloorStyle& s, double u, double v) {
  const double grout = 0.04;
  const double fu = u - s.period * std::floor(u / s.period);
  const double fv = v - s.period * std::floor(v / s.period);
  if (fu < grout || fv < grout) return s.colourB;
  const bool odd = ((cellIndex(u, s.period) + cellIndex(v, s.period)) & 1) != 0;
  return odd ? blend(s.colourA, s.colourB, 0.25) : s.colourA;
}

cv::Vec3b checker(const FloorStyle& s, double u, double v) {
  const bool odd = ((cellIndex(u, s.period) + cellIndex(v, s.period)) & 1) != 0;
  return odd ? s.colourB : s.colourA;
}

cv::Vec3b stripes(const FloorStyle& s, double u, double v) {
  const double across = s.alongX ? v : u;
  return (cellIndex(across, s.period) & 1) != 0 ? s.colourB : s.colourA;
}

// Planks of width period/2 running along one axis, 4·period long, staggered per row;
// each plank has its own shade between A and B; seams in B.
cv::Vec3b planks(const FloorStyle& s, double u, double v) {
  const double along = s.alongX ? u : v, across = s.alongX ? v : u;
  const double w = 0.5 * s.period, len = 4.0 * s.period;
  const std::int64_t row = cellIndex(across, w);
  const double shifted = along + 0.37 * len * static_cast<double>(row & 3);
  const std::int64_t col = cellIndex(shifted, len);
  const double fa = across - w * static_cast<double>(row);
  const double fl = shifted - len * static_cast<double>(col);
  if (fa < 0.02 || fl < 0.03) return s.colourB;
  return blend(s.colourA, s.colourB, 0.6 * hash01(row, col));
}

// A round rug centred in the area: concentric rings (B and a tint of A) on a
// checker-free background of plain colour A.
cv::Vec3b rug(const FloorArea& area, double u, double v) {
  const FloorStyle& s = area.style;
  const double cu = 0.5 * area.box.width(), cv_ = 0.5 * area.box.height();
  const double radius = std::max(0.5, std::min(cu, cv_) - 0.4);
  const double r = std::hypot(u - cu, v - cv_);
  if (r > radius) return blend(s.colourA, cv::Vec3b{128, 128, 128}, 0.5);
  const bool ring = (cellIndex(r, 0.5 * s.period) & 1) != 0;
  return ring ? s.colourB : s.colourA;
}

}  // namespace

cv::Vec3b floorColourAt(const FloorArea& area, const Eigen::Vector2d& p) {
  const double u = p.x() - area.box.x0, v = p.y() - area.box.y0;
  switch (area.style.pattern) {
    case FloorPattern::Tiles:
      return tiles(area.style, u, v);
    case FloorPattern::Checker:
      return checker(area.style, u, v);
    case FloorPattern::Stripes:
      return stripes(area.style, u, v);
    case FloorPattern::Planks:
      return planks(area.style, u, v);
    case FloorPattern::Rug:
      return rug(area, u, v);
  }
  return area.style.colourA;
}

}  // namespace pfslam::sim
