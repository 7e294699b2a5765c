#include "sim/sim_world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "sim/floor_pattern.h"

namespace pfslam::sim {
namespace {

// Raster index range [c0, c1) × [r0, r1) of the cells whose centres lie inside a box.
cv::Rect cellsOf(const Box& b, double ox, double oy, double cell, cv::Size size) {
  const int c0 = static_cast<int>(std::ceil((b.x0 - ox) / cell - 0.5));
  const int r0 = static_cast<int>(std::ceil((b.y0 - oy) / cell - 0.5));
  const int c1 = static_cast<int>(std::floor((b.x1 - ox) / cell - 0.5)) + 1;
  const int r1 = static_cast<int>(std::floor((b.y1 - oy) / cell - 0.5)) + 1;
  return cv::Rect(c0, r0, std::max(0, c1 - c0), std::max(0, r1 - r0)) & cv::Rect({0, 0}, size);
}

}  // namespace

SimWorld::SimWorld(Layout layout, const WorldOptions& options)
    : layout_(std::move(layout)), cell_(options.cellSize) {
  if (!(cell_ > 0.0)) throw ConfigError("sim.world.cellSize: expected > 0 metres");
  // Origin on a multiple of 0.1 m so that rasters at 0.025/0.05/0.1 m share cell edges.
  originX_ = std::floor((layout_.extent.x0 - options.margin) / 0.1) * 0.1;
  originY_ = std::floor((layout_.extent.y0 - options.margin) / 0.1) * 0.1;
  const int cols =
      static_cast<int>(std::ceil((layout_.extent.x1 + options.margin - originX_) / 0.1)) *
      static_cast<int>(std::lround(0.1 / cell_));
  const int rows =
      static_cast<int>(std::ceil((layout_.extent.y1 + options.margin - originY_) / 0.1)) *
      static_cast<int>(std::lround(0.1 / cell_));
  occupied_ = cv::Mat::zeros(rows, cols, CV_8UC1);
  height_ = cv::Mat::zeros(rows, cols, CV_32FC1);
  solidBgr_ = cv::Mat::zeros(rows, cols, CV_8UC3);
  floorBgr_ = cv::Mat(rows, cols, CV_8UC3, cv::Scalar(90, 90, 90));
  rasterise();
}

SimWorld SimWorld::generate(std::uint64_t seed, const WorldOptions& options) {
  return SimWorld(generateLayout(seed), options);
}

void SimWorld::rasterise() {
  const cv::Size size = occupied_.size();
  for (const FloorArea& area : layout_.floors) {
    const cv::Rect r = cellsOf(area.box, originX_, originY_, cell_, size);
    for (int row = r.y; row < r.y + r.height; ++row) {
      for (int col = r.x; col < r.x + r.width; ++col) {
        const Eigen::Vector2d p{originX_ + (col + 0.5) * cell_, originY_ + (row + 0.5) * cell_};
        floorBgr_.at<cv::Vec3b>(row, col) = floorColourAt(area, p);
      }
    }
  }
  for (const Solid& s : layout_.solids) {
    const cv::Rect r = cellsOf(s.box, originX_, originY_, cell_, size);
    occupied_(r).setTo(255);
    height_(r).setTo(s.height);
    solidBgr_(r).setTo(cv::Scalar(s.colour[0], s.colour[1], s.colour[2]));
  }
  for (const Box& o : layout_.openings) {
    const cv::Rect r = cellsOf(o, originX_, originY_, cell_, size);
    occupied_(r).setTo(0);
    height_(r).setTo(0.0F);
  }
  cv::Mat free = occupied_ == 0;
  cv::distanceTransform(free, clearance_, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
}

bool SimWorld::solid(const Eigen::Vector2d& p) const {
  const int col = static_cast<int>(std::floor((p.x() - originX_) / cell_));
  const int row = static_cast<int>(std::floor((p.y() - originY_) / cell_));
  return !inside(col, row) || occupied_.at<unsigned char>(row, col) != 0;
}

double SimWorld::clearance(const Eigen::Vector2d& p) const {
  const int col = static_cast<int>(std::floor((p.x() - originX_) / cell_));
  const int row = static_cast<int>(std::floor((p.y() - originY_) / cell_));
  if (!inside(col, row)) return 0.0;
  return std::max(0.0, (clearance_.at<float>(row, col) - std::numbers::sqrt2) * cell_);
}

RayHit SimWorld::castRay(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction,
                         double maxRange) const {
  const double ux = (origin.x() - originX_) / cell_, uy = (origin.y() - originY_) / cell_;
  const double dx = direction.x(), dy = direction.y();
  const double tMax = maxRange / cell_;  // in cells
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double t = 0.0;
  while (t <= tMax) {
    const double px = ux + t * dx, py = uy + t * dy;
    const int col = static_cast<int>(std::floor(px)), row = static_cast<int>(std::floor(py));
    if (!inside(col, row)) return {};
    if (occupied_.at<unsigned char>(row, col) != 0) return {true, t * cell_, col, row};
    // Free space: jump by the clearance lower bound (the point lies within half a cell
    // diagonal of its cell centre, and so does any point of the nearest solid cell).
    const double skip = clearance_.at<float>(row, col) - std::numbers::sqrt2;
    if (skip > 1.0) {
      t += skip;
      continue;
    }
    // Near a solid: step exactly to the boundary of the next cell along the ray.
    const double ex = dx > 0 ? (col + 1 - px) / dx : dx < 0 ? (col - px) / dx : kInf;
    const double ey = dy > 0 ? (row + 1 - py) / dy : dy < 0 ? (row - py) / dy : kInf;
    t += std::min(ex, ey) + 1e-9;
  }
  return {};
}

cv::Vec3b SimWorld::floorColour(const Eigen::Vector2d& p) const {
  const int col = static_cast<int>(std::floor((p.x() - originX_) / cell_));
  const int row = static_cast<int>(std::floor((p.y() - originY_) / cell_));
  if (!inside(col, row)) return {90, 90, 90};
  return floorBgr_.at<cv::Vec3b>(row, col);
}

cv::Vec3b SimWorld::solidColour(int col, int row, double z) const {
  if (!inside(col, row)) return {0, 0, 0};
  const cv::Vec3b c = solidBgr_.at<cv::Vec3b>(row, col);
  if (z >= 0.1) return c;
  return {static_cast<unsigned char>(c[0] / 2), static_cast<unsigned char>(c[1] / 2),
          static_cast<unsigned char>(c[2] / 2)};
}

double SimWorld::solidHeight(int col, int row) const {
  return inside(col, row) ? height_.at<float>(row, col) : 0.0;
}

GroundTruth SimWorld::groundTruth(double resolution) const {
  const int f = static_cast<int>(std::lround(resolution / cell_));
  if (f < 1 || std::abs(f * cell_ - resolution) > 1e-9 || cols() % f != 0 || rows() % f != 0) {
    throw ConfigError("sim ground truth resolution " + std::to_string(resolution) +
                      " m: expected an integer multiple of the world cell size " +
                      std::to_string(cell_) + " m dividing the raster");
  }
  GroundTruth gt;
  gt.originX = originX_;
  gt.originY = originY_;
  gt.resolution = resolution;
  const cv::Size coarse(cols() / f, rows() / f);
  cv::resize(occupied_, gt.occupancy, coarse, 0, 0, cv::INTER_AREA);
  gt.occupancy = gt.occupancy > 0;  // any solid fine cell → occupied (255)
  cv::resize(floorBgr_, gt.floorColour, coarse, 0, 0, cv::INTER_AREA);
  gt.floorColour.setTo(cv::Scalar(0, 0, 0), gt.occupancy);
  return gt;
}

}  // namespace pfslam::sim
