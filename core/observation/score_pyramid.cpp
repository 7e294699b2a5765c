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

MaxPyramid::MaxPyramid(ScoreRaster base, int levels) {
  levels_.reserve(static_cast<std::size_t>(std::max(1, levels)));
  levels_.push_back(std::move(base));
  for (int h = 1; h < levels; ++h) {
    const ScoreRaster& below = levels_.back();
    const int s = 1 << (h - 1);  // M_h(c) = max of M_{h−1} at c, c + s·(1,0), (0,1), (1,1)
    ScoreRaster next = below;
    const int w = below.width, ht = below.height;
    for (int v = 0; v < ht; ++v) {
      float* out = next.values.data() + static_cast<std::size_t>(v) * w;
      const float* r0 = below.values.data() + static_cast<std::size_t>(v) * w;
      const float* r1 = v + s < ht ? r0 + static_cast<std::size_t>(s) * w : nullptr;
      for (int u = 0; u < w; ++u) {
        float m = r0[u];
        if (u + s < w) m = std::max(m, r0[u + s]);
        if (r1) {
          m = std::max(m, r1[u]);
          if (u + s < w) m = std::max(m, r1[u + s]);
        }
        out[u] = m;
      }
    }
    levels_.push_back(std::move(next));
  }
}

}  // namespace pfslam
