#include "mapping/occupancy_grid.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "mapping/bresenham.h"

namespace pfslam {
namespace {

float logit(double p) {
  return static_cast<float>(std::log(p / (1.0 - p)));
}

// A std::bad_alloc of the grid's buffers, reported with what was being allocated.
[[noreturn]] void throwGridTooLarge(int width, int height, double resolution) {
  const double cells = static_cast<double>(width) * height;
  throw ResourceError("cannot allocate an occupancy grid of " + std::to_string(width) + " x " +
                      std::to_string(height) + " cells (" + std::to_string(cells * 7.0 / 1e6) +
                      " MB at " + std::to_string(resolution) +
                      " m per cell): coarsen mapping.resolution or lower --max-memory's estimate");
}

}  // namespace

OccupancyGrid::OccupancyGrid(const MappingOptions& options, const Eigen::Vector2d& centre)
    : options_(options),
      resolution_(options.resolution),
      occupiedLogOdds_(logit(options.occupiedThreshold)),
      freeLogOdds_(logit(options.freeThreshold)) {
  const int side = std::max(1, static_cast<int>(std::ceil(options.initialSize / resolution_)));
  // Origins are whole multiples of the resolution so that grown grids stay aligned.
  originX_ = (std::floor(centre.x() / resolution_) - side / 2) * resolution_;
  originY_ = (std::floor(centre.y() / resolution_) - side / 2) * resolution_;
  width_ = height_ = side;
  try {
    logOdds_.assign(static_cast<std::size_t>(width_) * height_, 0.0F);
    raster_.assign(static_cast<std::size_t>(rasterStride()) * rasterRows(), 0);
    rebuildSmoothed();
  } catch (const std::bad_alloc&) {
    throwGridTooLarge(width_, height_, resolution_);
  }
}

Eigen::Vector2i OccupancyGrid::cellOf(double x, double y) const {
  return {static_cast<int>(std::floor((x - originX_) / resolution_)),
          static_cast<int>(std::floor((y - originY_) / resolution_))};
}

double OccupancyGrid::probability(int col, int row) const {
  return 1.0 / (1.0 + std::exp(-static_cast<double>(logOdds(col, row))));
}

CellState OccupancyGrid::state(int col, int row) const {
  const float l = logOdds(col, row);
  if (l > occupiedLogOdds_) return CellState::Occupied;
  if (l < freeLogOdds_) return CellState::Free;
  return CellState::Unknown;
}

void OccupancyGrid::addLogOdds(int col, int row, float delta) {
  float& l = logOdds_[index(col, row)];
  l = std::clamp(l + delta, static_cast<float>(options_.logOddsMin),
                 static_cast<float>(options_.logOddsMax));
  const std::size_t at = rasterCell(col, row);
  const std::uint8_t occupied = l > occupiedLogOdds_ ? 1 : 0;
  if (occupied == raster_[at]) return;
  raster_[at] = occupied;
  updateNeighbourhood(at, occupied ? 1 : -1);
}

void OccupancyGrid::updateNeighbourhood(std::size_t at, int delta) {
  const std::ptrdiff_t stride = rasterStride();
  for (std::ptrdiff_t dr = -stride; dr <= stride; dr += stride) {
    for (std::ptrdiff_t dc = -1; dc <= 1; ++dc) {
      const std::size_t n = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(at) + dr + dc);
      occupiedAround_[n] = static_cast<std::uint8_t>(occupiedAround_[n] + delta);
      smoothed_[n] = raster_[n] ? 2 : (occupiedAround_[n] > 0 ? 1 : 0);
    }
  }
}

void OccupancyGrid::rebuildSmoothed() {
  occupiedAround_.assign(raster_.size(), 0);
  smoothed_.assign(raster_.size(), 0);
  for (int r = 0; r < height_; ++r) {
    for (int c = 0; c < width_; ++c) {
      const std::size_t at = rasterCell(c, r);
      if (raster_[at]) updateNeighbourhood(at, 1);
    }
  }
}

void OccupancyGrid::ensureContains(double minX, double minY, double maxX, double maxY) {
  const Eigen::Vector2i lo = cellOf(minX, minY);
  const Eigen::Vector2i hi = cellOf(maxX, maxY);
  if (lo.x() >= 0 && lo.y() >= 0 && hi.x() < width_ && hi.y() < height_) return;
  const int margin = static_cast<int>(std::ceil(options_.growMargin / resolution_));
  const int col0 = lo.x() < 0 ? lo.x() - margin : 0;
  const int row0 = lo.y() < 0 ? lo.y() - margin : 0;
  const int col1 = hi.x() >= width_ ? hi.x() + 1 + margin : width_;
  const int row1 = hi.y() >= height_ ? hi.y() + 1 + margin : height_;
  resize(col0, row0, col1 - col0, row1 - row0);
}

void OccupancyGrid::resize(int col0, int row0, int newWidth, int newHeight) {
  try {
    resizeCells(col0, row0, newWidth, newHeight);
  } catch (const std::bad_alloc&) {
    throwGridTooLarge(newWidth, newHeight, resolution_);
  }
}

void OccupancyGrid::resizeCells(int col0, int row0, int newWidth, int newHeight) {
  std::vector<float> cells(static_cast<std::size_t>(newWidth) * newHeight, 0.0F);
  for (int r = 0; r < height_; ++r) {
    std::copy_n(&logOdds_[index(0, r)], width_,
                &cells[static_cast<std::size_t>(r - row0) * newWidth + (-col0)]);
  }
  logOdds_.swap(cells);
  originX_ += col0 * resolution_;
  originY_ += row0 * resolution_;
  width_ = newWidth;
  height_ = newHeight;
  raster_.assign(static_cast<std::size_t>(rasterStride()) * rasterRows(), 0);
  for (int r = 0; r < height_; ++r) {
    for (int c = 0; c < width_; ++c)
      raster_[rasterCell(c, r)] = logOdds_[index(c, r)] > occupiedLogOdds_ ? 1 : 0;
  }
  rebuildSmoothed();
  ++revision_;
}

void OccupancyGrid::integrateRay(const Eigen::Vector2i& from, const Eigen::Vector2i& to, bool hit) {
  const float miss = -static_cast<float>(options_.logOddsMiss);
  bresenhamLine(from.x(), from.y(), to.x(), to.y(), [&](int c, int r) {
    if (c == to.x() && r == to.y()) return;
    addLogOdds(c, r, miss);
  });
  if (hit) addLogOdds(to.x(), to.y(), static_cast<float>(options_.logOddsHit));
}

void OccupancyGrid::integrate(const PreparedScan& scan, const Pose2& bodyPose) {
  const double c = std::cos(bodyPose.theta), s = std::sin(bodyPose.theta);
  const auto toWorld = [&](const Eigen::Vector2f& p) {
    return Eigen::Vector2d(bodyPose.x + c * p.x() - s * p.y(), bodyPose.y + s * p.x() + c * p.y());
  };
  const Eigen::Vector2d origin = toWorld(scan.origin);
  Eigen::Vector2d lo = origin, hi = origin;
  for (const auto* points : {&scan.hits, &scan.clearRays}) {
    for (const auto& p : *points) {
      const Eigen::Vector2d w = toWorld(p);
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
  }
  ensureContains(lo.x(), lo.y(), hi.x(), hi.y());
  const Eigen::Vector2i from = cellOf(origin.x(), origin.y());
  for (const auto& p : scan.clearRays) {
    const Eigen::Vector2d w = toWorld(p);
    integrateRay(from, cellOf(w.x(), w.y()), false);
  }
  for (const auto& p : scan.hits) {
    const Eigen::Vector2d w = toWorld(p);
    integrateRay(from, cellOf(w.x(), w.y()), true);
  }
  ++revision_;
}

GridImage OccupancyGrid::toImage() const {
  GridImage g;
  g.originX = originX_;
  g.originY = originY_;
  g.resolution = resolution_;
  g.width = width_;
  g.height = height_;
  g.logOdds = logOdds_;
  g.occupiedThreshold = options_.occupiedThreshold;
  g.freeThreshold = options_.freeThreshold;
  return g;
}

}  // namespace pfslam
