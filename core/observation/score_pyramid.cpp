#include "observation/score_pyramid.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pfslam {

ScoreRaster likelihoodScores(const TiledGrid& grid, double sigma, int cx0, int cy0, int width,
                             int height) {
  ScoreRaster r;
  r.cx0 = cx0;
  r.cy0 = cy0;
  r.width = std::max(0, width);
  r.height = std::max(0, height);
  r.resolution = grid.resolution();
  r.values.assign(static_cast<std::size_t>(r.width) * r.height, 0.0F);
  // Scores per stored distance code (distance in cells · kDistanceScale).
  std::array<float, 256> table{};
  const int far =
      static_cast<int>(std::lround(grid.maxDistanceCells() * TiledGrid::kDistanceScale));
  const double scale = grid.resolution() / TiledGrid::kDistanceScale;
  for (int code = 0; code < 256; ++code) {
    const double d = code * scale;
    table[static_cast<std::size_t>(code)] =
        code < far ? static_cast<float>(std::exp(-d * d / (2.0 * sigma * sigma))) : 0.0F;
  }
  constexpr int kLast = TiledGrid::kTileSide - 1;
  for (int v = 0; v < r.height; ++v) {
    const int cy = cy0 + v;
    float* row = r.values.data() + static_cast<std::size_t>(v) * r.width;
    for (int u = 0; u < r.width;) {
      const int cx = cx0 + u;
      // One tile look-up per run of cells in the same tile row.
      const int run = std::min(r.width - u, kLast - (cx & kLast) + 1);
      if (const TiledGrid::Tile* tile = grid.tileOfCell(cx, cy)) {
        const int base = (cy & kLast) << TiledGrid::kTileShift;
        for (int k = 0; k < run; ++k)
          row[u + k] = table[tile->distance[static_cast<std::size_t>(base + ((cx + k) & kLast))]];
      }
      u += run;
    }
  }
  return r;
}

void keepOldMap(ScoreRaster& r, const CellStamp& stampOf, double before) {
  for (int v = 0; v < r.height; ++v) {
    float* row = r.values.data() + static_cast<std::size_t>(v) * r.width;
    for (int u = 0; u < r.width; ++u)
      if (!(stampOf(r.cx0 + u, r.cy0 + v) < before)) row[u] = 0.0F;
  }
}

ScoreRaster oldMapScores(const TiledGrid& grid, double sigma, double before, int cx0, int cy0,
                         int width, int height) {
  ScoreRaster r = likelihoodScores(grid, sigma, cx0, cy0, width, height);
  // keepOldMap() with the tile's stamp read once per run of cells in one tile row
  // (stamps are per tile), not through a CellStamp call per cell.
  constexpr int kLast = TiledGrid::kTileSide - 1;
  for (int v = 0; v < r.height; ++v) {
    const int cy = r.cy0 + v;
    float* row = r.values.data() + static_cast<std::size_t>(v) * r.width;
    for (int u = 0; u < r.width;) {
      const int cx = r.cx0 + u;
      const int run = std::min(r.width - u, kLast - (cx & kLast) + 1);
      if (!(grid.stampOfCell(cx, cy) < before)) std::fill_n(row + u, run, 0.0F);
      u += run;
    }
  }
  return r;
}

std::vector<Eigen::Vector2f> endpointsOnOldMap(const CellStamp& stampOf, double resolution,
                                               const std::vector<Eigen::Vector2f>& body,
                                               const Pose2& pose, int stride, double before) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta), inverse = 1.0 / resolution;
  std::vector<Eigen::Vector2f> old;
  for (std::size_t i = 0; i < body.size(); i += static_cast<std::size_t>(std::max(1, stride))) {
    const Eigen::Vector2f& p = body[i];
    const int cx = static_cast<int>(std::floor((pose.x + c * p.x() - s * p.y()) * inverse));
    const int cy = static_cast<int>(std::floor((pose.y + s * p.x() + c * p.y()) * inverse));
    if (stampOf(cx, cy) < before) old.push_back(p);
  }
  return old;
}

double meanScoreAt(const ScoreRaster& r, const std::vector<Eigen::Vector2f>& body,
                   const Pose2& pose, int stride) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta), inverse = 1.0 / r.resolution;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < body.size(); i += static_cast<std::size_t>(std::max(1, stride))) {
    const Eigen::Vector2f& p = body[i];
    sum += r.at(static_cast<int>(std::floor((pose.x + c * p.x() - s * p.y()) * inverse)),
                static_cast<int>(std::floor((pose.y + s * p.x() + c * p.y()) * inverse)));
    ++n;
  }
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

namespace {

// Smoothed raster value at world point (x, y), 0 outside the grid.
std::uint8_t smoothedAt(const OccupancyGrid& grid, double x, double y) {
  const Eigen::Vector2i c = grid.cellOf(x, y);
  if (!grid.contains(c.x(), c.y())) return 0;
  return grid.smoothedAt(c.x(), c.y());
}

}  // namespace

ScoreRaster occupancyScores(const OccupancyGrid& grid, int cx0, int cy0, int width, int height) {
  ScoreRaster r;
  r.cx0 = cx0;
  r.cy0 = cy0;
  r.width = std::max(0, width);
  r.height = std::max(0, height);
  const double res = grid.resolution();
  r.resolution = res;
  r.values.assign(static_cast<std::size_t>(r.width) * r.height, 0.0F);
  for (int v = 0; v < r.height; ++v) {
    float* row = r.values.data() + static_cast<std::size_t>(v) * r.width;
    const double y = (cy0 + v + 0.5) * res;
    for (int u = 0; u < r.width; ++u) row[u] = 0.5F * smoothedAt(grid, (cx0 + u + 0.5) * res, y);
  }
  return r;
}

double nearOccupiedFraction(const OccupancyGrid& grid, const std::vector<Eigen::Vector2f>& body,
                            const Pose2& pose) {
  if (body.empty()) return 0.0;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  std::size_t near = 0;
  for (const auto& p : body) {
    if (smoothedAt(grid, pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y()) > 0)
      ++near;
  }
  return static_cast<double>(near) / static_cast<double>(body.size());
}

MaxPyramid::MaxPyramid(ScoreRaster base, int levels) {
  levels_.reserve(static_cast<std::size_t>(std::max(1, levels)));
  levels_.push_back(std::move(base));
  for (int h = 1; h < levels; ++h) {
    const ScoreRaster& below = levels_.back();
    const int s = 1 << (h - 1);  // M_h(c) = max of M_{h−1} at c, c + s·(1,0), (0,1), (1,1)
    ScoreRaster next = below;
    const int w = below.width, ht = below.height;
    // The same maxima in the same order as one loop with bounds tests, split where the
    // tests change so that the inner loops have no branches (and vectorise).
    const int inside = std::max(0, w - s);  // columns u with u + s < w
    for (int v = 0; v < ht; ++v) {
      float* out = next.values.data() + static_cast<std::size_t>(v) * w;
      const float* r0 = below.values.data() + static_cast<std::size_t>(v) * w;
      if (v + s < ht) {
        const float* r1 = r0 + static_cast<std::size_t>(s) * w;
        for (int u = 0; u < inside; ++u)
          out[u] = std::max(std::max(std::max(r0[u], r0[u + s]), r1[u]), r1[u + s]);
        for (int u = inside; u < w; ++u) out[u] = std::max(r0[u], r1[u]);
      } else {
        for (int u = 0; u < inside; ++u) out[u] = std::max(r0[u], r0[u + s]);
        for (int u = inside; u < w; ++u) out[u] = r0[u];
      }
    }
    levels_.push_back(std::move(next));
  }
}

}  // namespace pfslam
