#include "observation/correlation_matcher.h"

#include <algorithm>
#include <cmath>

#include "geometry/angle.h"
#include "observation/shift_degeneracy.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pfslam {
namespace {

constexpr double kFloorBias = 1 << 24;  // floor(v) = int(v + bias) − bias for |v| < bias
// A window (k cells each way, rows read 16 bytes wide by the vector kernels) stays inside
// the halo of the tile holding its centre cell.
static_assert(CorrelationOptions::kMaxWindowHalfCells <= OccupancyGrid::kHalo);
static_assert(16 - 1 <= OccupancyGrid::kHalo);

// Addresses of the window corners (cell − k in x and y) of every endpoint, each in the
// raster of the tile that holds the endpoint (OccupancyGrid::rasterAt: the tile's halo
// covers the window, rows kRasterStride apart); returns how many were written. Endpoints
// whose cell cannot be represented are left out (they lie far off the map, where every
// cell is unknown, zero).
std::size_t windowStarts(const OccupancyGrid& grid, const std::vector<Eigen::Vector2f>& body,
                         const Pose2& pose, int k, bool smoothed, const std::uint8_t** out) {
  const double inv = 1.0 / grid.resolution();
  const double px = (pose.x - grid.originX()) * inv + kFloorBias;
  const double py = (pose.y - grid.originY()) * inv + kFloorBias;
  const double c = std::cos(pose.theta) * inv, s = std::sin(pose.theta) * inv;
  using Grid = OccupancyGrid;
  const Grid::RasterTable table = grid.rasterTable(smoothed);
  // Lattice cell relative to the table's first tile, floor(f) − bias + base − side·x0, in
  // one subtraction per axis; the window's corner (cell − k) and the halo in one offset.
  const std::int64_t bias = static_cast<std::int64_t>(kFloorBias);
  const std::int64_t offX = bias - table.colBase + (std::int64_t{table.x0} << Grid::kTileShift);
  const std::int64_t offY = bias - table.rowBase + (std::int64_t{table.y0} << Grid::kTileShift);
  const std::ptrdiff_t corner =
      static_cast<std::ptrdiff_t>(Grid::kHalo - k) * (Grid::kRasterStride + 1);
  constexpr std::int64_t mask = Grid::kTileSide - 1;
  const std::uint8_t** const first = out;
  for (const Eigen::Vector2f& b : body) {
    const double fx = px + c * b.x() - s * b.y();
    const double fy = py + s * b.x() + c * b.y();
    // 0 < f < 2·bias on both axes (false for NaN), with one branch.
    if (!((std::abs(fx - kFloorBias) < kFloorBias) & (std::abs(fy - kFloorBias) < kFloorBias)))
      continue;
    const std::int64_t x = static_cast<std::int64_t>(fx) - offX;
    const std::int64_t y = static_cast<std::int64_t>(fy) - offY;
    const std::uint64_t tx = static_cast<std::uint64_t>(x) >> Grid::kTileShift;
    const std::uint64_t ty = static_cast<std::uint64_t>(y) >> Grid::kTileShift;
    const std::uint8_t* raster =
        tx < table.nx && ty < table.ny ? table.rasters[ty * table.nx + tx] : table.zero;
    *out++ = raster + ((y & mask) * Grid::kRasterStride + (x & mask) + corner);
  }
  return static_cast<std::size_t>(out - first);
}

#if defined(__SSE2__)
// Sums the Side×Side windows with byte adds; bytes are flushed to 16-bit lanes every
// `block` endpoints (255 for binary cells of 0 or 1, 127 for smoothed cells of at most 2,
// so a byte lane cannot overflow).
template <int Side>
void accumulateWindows(const std::uint8_t* const* starts, std::size_t n, std::size_t block,
                       std::int32_t* scores) {
  constexpr int stride = OccupancyGrid::kRasterStride;
  static_assert(Side <= 16, "one 16-byte load per window row");
  const __m128i zero = _mm_setzero_si128();
  __m128i lo[Side], hi[Side];
  for (int r = 0; r < Side; ++r) lo[r] = hi[r] = zero;
  for (std::size_t begin = 0; begin < n; begin += block) {
    const std::size_t end = std::min(n, begin + block);
    __m128i acc[Side];
    for (int r = 0; r < Side; ++r) acc[r] = zero;
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint8_t* p = starts[i];
      for (int r = 0; r < Side; ++r) {
        acc[r] =
            _mm_add_epi8(acc[r], _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + r * stride)));
      }
    }
    for (int r = 0; r < Side; ++r) {
      lo[r] = _mm_add_epi16(lo[r], _mm_unpacklo_epi8(acc[r], zero));
      hi[r] = _mm_add_epi16(hi[r], _mm_unpackhi_epi8(acc[r], zero));
    }
  }
  alignas(16) std::uint16_t lanes[16];
  for (int r = 0; r < Side; ++r) {
    _mm_store_si128(reinterpret_cast<__m128i*>(lanes), lo[r]);
    _mm_store_si128(reinterpret_cast<__m128i*>(lanes + 8), hi[r]);
    for (int c = 0; c < Side; ++c) scores[r * Side + c] = lanes[c];
  }
}
#endif

// Portable path for any window size.
void accumulateWindowsScalar(int side, const std::uint8_t* const* starts, std::size_t n,
                             std::int32_t* scores) {
  constexpr int stride = OccupancyGrid::kRasterStride;
  std::fill(scores, scores + side * side, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = starts[i];
    for (int r = 0; r < side; ++r) {
      for (int c = 0; c < side; ++c) scores[r * side + c] += p[r * stride + c];
    }
  }
}

using Kernel = void (*)(const std::uint8_t* const*, std::size_t, std::size_t, std::int32_t*);

Kernel vectorKernel(int side) {
#if defined(__SSE2__)
  switch (side) {
    case 1:
      return &accumulateWindows<1>;
    case 3:
      return &accumulateWindows<3>;
    case 5:
      return &accumulateWindows<5>;
    case 7:
      return &accumulateWindows<7>;
    case 9:
      return &accumulateWindows<9>;
    case 11:
      return &accumulateWindows<11>;
    case 13:
      return &accumulateWindows<13>;
    case 15:
      return &accumulateWindows<15>;
    default:
      return nullptr;
  }
#else
  (void)side;
  return nullptr;
#endif
}

}  // namespace

CorrelationMatcher::CorrelationMatcher(const CorrelationOptions& options) : options_(options) {}

double CorrelationMatcher::yawOffset(int j) const {
  return (j - 0.5 * (options_.yawOffsets - 1)) * options_.yawStep;
}

void CorrelationMatcher::binaryScores(const OccupancyGrid& grid,
                                      const std::vector<Eigen::Vector2f>& body, const Pose2& pose,
                                      CorrelationWorkspace& work) const {
  const int k = options_.windowHalfCells, side = windowSide();
  const Kernel kernel = vectorKernel(side);
  work.windowStart.resize(body.size());
  work.scores.resize(static_cast<std::size_t>(side) * side);
  const bool smoothed = options_.score == CorrelationScore::SmoothedBinary;
  const std::size_t n = windowStarts(grid, body, pose, k, smoothed, work.windowStart.data());
  if (kernel) {
    kernel(work.windowStart.data(), n, smoothed ? 127 : 255, work.scores.data());
  } else {
    accumulateWindowsScalar(side, work.windowStart.data(), n, work.scores.data());
  }
}

void CorrelationMatcher::logOddsScores(const OccupancyGrid& grid,
                                       const std::vector<Eigen::Vector2f>& body, const Pose2& pose,
                                       CorrelationWorkspace& work) const {
  const int k = options_.windowHalfCells, side = windowSide();
  work.logOddsScores.assign(static_cast<std::size_t>(side) * side, 0.0F);
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const Eigen::Vector2f& b : body) {
    const Eigen::Vector2i cell =
        grid.cellOf(pose.x + c * b.x() - s * b.y(), pose.y + s * b.x() + c * b.y());
    for (int dy = -k; dy <= k; ++dy) {
      for (int dx = -k; dx <= k; ++dx) {
        if (!grid.contains(cell.x() + dx, cell.y() + dy)) continue;
        work.logOddsScores[(dy + k) * side + dx + k] += grid.logOdds(cell.x() + dx, cell.y() + dy);
      }
    }
  }
}

void CorrelationMatcher::scoreWindow(const OccupancyGrid& grid,
                                     const std::vector<Eigen::Vector2f>& body, const Pose2& pose,
                                     CorrelationWorkspace& work, std::vector<double>& out) const {
  const std::size_t cells = static_cast<std::size_t>(windowSide()) * windowSide();
  out.resize(cells);
  if (options_.score != CorrelationScore::LogOdds) {
    binaryScores(grid, body, pose, work);
    for (std::size_t i = 0; i < cells; ++i) out[i] = work.scores[i];
  } else {
    logOddsScores(grid, body, pose, work);
    for (std::size_t i = 0; i < cells; ++i) out[i] = work.logOddsScores[i];
  }
}

namespace {

// Vertex of the parabola through (−1, a), (0, b), (1, c), in [−0.5, 0.5]; 0 when the
// three values are not strictly concave (flat or rising: no interior peak to fit).
double parabolaVertex(double a, double b, double c) {
  const double curvature = a - 2.0 * b + c;
  if (!(curvature < 0.0)) return 0.0;
  return std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
}

}  // namespace

// The best lattice offset seen so far. Ties go to the offset nearest the unshifted pose
// (squared shift in cells + squared yaw steps), so a flat correlation leaves it in place.
struct BestOffset {
  MatchResult result;
  double score = -1e300;
  double distance = 1e300;
  void consider(double s, int dx, int dy, int j, double yawSteps) {
    const double d = dx * dx + dy * dy + yawSteps * yawSteps;
    if (s > score || (s == score && d < distance)) {
      score = s;
      distance = d;
      result.dx = dx;
      result.dy = dy;
      result.yawIndex = j;
    }
  }
};

double CorrelationMatcher::yawSteps(int j) const {
  return j - 0.5 * (options_.yawOffsets - 1);
}

MatchResult CorrelationMatcher::match(const OccupancyGrid& grid,
                                      const std::vector<Eigen::Vector2f>& body, const Pose2& pose,
                                      CorrelationWorkspace& work) const {
  const int k = options_.windowHalfCells, side = windowSide();
  const std::size_t cells = static_cast<std::size_t>(side) * side;
  const bool binary = options_.score != CorrelationScore::LogOdds;  // a byte raster
  // Penalised scores of every shift and yaw offset, kept for the sub-cell fit and the
  // degeneracy test.
  const bool keep = options_.subCellRefine || options_.degeneracyRatio > 0.0;
  if (keep) work.penalised.resize(cells * static_cast<std::size_t>(options_.yawOffsets));
  BestOffset best;
  for (int j = 0; j < options_.yawOffsets; ++j) {
    const double steps = yawSteps(j);
    const Pose2 hypothesis{pose.x, pose.y, pose.theta + yawOffset(j)};
    if (binary) {
      binaryScores(grid, body, hypothesis, work);
    } else {
      logOddsScores(grid, body, hypothesis, work);
    }
    for (int r = 0; r < side; ++r) {
      for (int col = 0; col < side; ++col) {
        const double shift = (r - k) * (r - k) + (col - k) * (col - k);
        const double score =
            (binary ? work.scores[r * side + col] : work.logOddsScores[r * side + col]) -
            options_.shiftPenalty * shift - options_.yawPenalty * steps * steps;
        if (keep) work.penalised[j * cells + r * side + col] = score;
        best.consider(score, col - k, r - k, j, steps);
      }
    }
  }
  std::optional<Eigen::Vector2d> flat;
  if (options_.degeneracyRatio > 0.0 && k >= 1) {
    flat = degenerateDirection(scoreHessian(unpenalisedScores(best.result.yawIndex, work), k),
                               options_.degeneracyRatio);
    if (flat) best = bestAcross(*flat, work);
  }
  best.result.score = best.score;
  best.result.pose = refinedPose(grid.resolution(), pose, best.result, flat, work);
  best.result.degenerate = flat;
  return best.result;
}

const double* CorrelationMatcher::unpenalisedScores(int j, CorrelationWorkspace& work) const {
  // The data's own scores: the stored penalised ones with the shift prior added back
  // (the yaw prior is one constant over the window).
  const int k = options_.windowHalfCells, side = windowSide();
  const std::size_t cells = static_cast<std::size_t>(side) * side;
  work.unpenalised.resize(cells);
  for (int r = 0; r < side; ++r)
    for (int col = 0; col < side; ++col)
      work.unpenalised[r * side + col] =
          work.penalised[j * cells + r * side + col] +
          options_.shiftPenalty * ((r - k) * (r - k) + (col - k) * (col - k));
  return work.unpenalised.data();
}

BestOffset CorrelationMatcher::bestAcross(const Eigen::Vector2d& flat,
                                          const CorrelationWorkspace& work) const {
  // Solution remapping (Zhang, Kaess, Singh, ICRA 2016): the search is restricted to the
  // constrained subspace, the lattice offsets within half a cell of the line through the
  // unshifted pose across the degenerate direction, at every yaw.
  const int k = options_.windowHalfCells, side = windowSide();
  const std::size_t cells = static_cast<std::size_t>(side) * side;
  BestOffset best;
  for (int j = 0; j < options_.yawOffsets; ++j)
    for (int dy = -k; dy <= k; ++dy)
      for (int dx = -k; dx <= k; ++dx)
        if (std::abs(flat.x() * dx + flat.y() * dy) <= 0.5)
          best.consider(work.penalised[j * cells + (dy + k) * side + dx + k], dx, dy, j,
                        yawSteps(j));
  return best;
}

Pose2 CorrelationMatcher::refinedPose(double resolution, const Pose2& pose, const MatchResult& best,
                                      const std::optional<Eigen::Vector2d>& flat,
                                      CorrelationWorkspace& work) const {
  const int k = options_.windowHalfCells, side = windowSide();
  const std::size_t cells = static_cast<std::size_t>(side) * side;
  const int j = best.yawIndex, dx = best.dx, dy = best.dy;
  double fx = 0.0, fy = 0.0, fyaw = 0.0;  // sub-cell / sub-step parts of the best offset
  if (options_.subCellRefine) {
    // Sub-cell refinement: a parabola through the best penalised score and its two
    // neighbours along each axis (x, y, yaw separately) puts the peak between lattice
    // points, as in the sub-pixel peak interpolation of image correlation and the
    // correlative scan matcher's refinement (Olson, "Real-time correlative scan
    // matching", ICRA 2009). A neighbour outside the window leaves that axis unrefined.
    const auto at = [&](int jj, int yy, int xx) {
      return work.penalised[jj * cells + (yy + k) * side + (xx + k)];
    };
    if (dx > -k && dx < k) fx = parabolaVertex(at(j, dy, dx - 1), best.score, at(j, dy, dx + 1));
    if (dy > -k && dy < k) fy = parabolaVertex(at(j, dy - 1, dx), best.score, at(j, dy + 1, dx));
    if (j > 0 && j + 1 < options_.yawOffsets)
      fyaw = parabolaVertex(at(j - 1, dy, dx), best.score, at(j + 1, dy, dx));
  }
  // Cells, world axes; nothing along the degenerate direction.
  const Eigen::Vector2d shift = withoutComponent(Eigen::Vector2d(dx + fx, dy + fy), flat);
  return Pose2{pose.x + shift.x() * resolution, pose.y + shift.y() * resolution,
               wrapAngle(pose.theta + yawOffset(j) + fyaw * options_.yawStep)};
}

}  // namespace pfslam
