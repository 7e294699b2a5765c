#include "observation/likelihood_field.h"

#include <cmath>

namespace pfslam {

LikelihoodField::LikelihoodField(const TiledGrid& grid, double sigma)
    : grid_(grid),
      sigma_(sigma),
      inverseResolution_(1.0 / grid.resolution()),
      resolution_(grid.resolution()),
      maxDistance_(grid.maxDistanceCells() * grid.resolution()) {}

void LikelihoodField::corners(int c0, int r0, float out[4]) const {
  constexpr int kLast = TiledGrid::kTileSide - 1;
  const auto* tile = grid_.tileOfCell(c0, r0);
  if ((c0 & kLast) != kLast && (r0 & kLast) != kLast) {
    // All four in one tile (the common case): one table look-up.
    const float far = grid_.maxDistanceCells();
    if (!tile) {
      out[0] = out[1] = out[2] = out[3] = far;
      return;
    }
    const int i = ((r0 & kLast) << TiledGrid::kTileShift) | (c0 & kLast);
    constexpr float s = 1.0F / TiledGrid::kDistanceScale;
    out[0] = tile->distance[i] * s;
    out[1] = tile->distance[i + 1] * s;
    out[2] = tile->distance[i + TiledGrid::kTileSide] * s;
    out[3] = tile->distance[i + TiledGrid::kTileSide + 1] * s;
    return;
  }
  out[0] = grid_.distanceCells(c0, r0);
  out[1] = grid_.distanceCells(c0 + 1, r0);
  out[2] = grid_.distanceCells(c0, r0 + 1);
  out[3] = grid_.distanceCells(c0 + 1, r0 + 1);
}

double LikelihoodField::distance(double x, double y) const {
  Eigen::Vector2d unused;
  return distance(x, y, unused);
}

double LikelihoodField::distance(double x, double y, Eigen::Vector2d& gradient) const {
  // Cell centres sit at (c + ½)·res: u, v in cell units relative to the centres.
  const double u = x * inverseResolution_ - 0.5, v = y * inverseResolution_ - 0.5;
  const double fc = std::floor(u), fr = std::floor(v);
  const double a = u - fc, b = v - fr;
  float d[4];
  corners(static_cast<int>(fc), static_cast<int>(fr), d);
  const double bottom = d[0] + a * (d[1] - d[0]);
  const double top = d[2] + a * (d[3] - d[2]);
  // d is in cells and (u, v) in cells: the gradient is metres per metre as it is.
  gradient.x() = (1.0 - b) * (d[1] - d[0]) + b * (d[3] - d[2]);
  gradient.y() = top - bottom;
  return (bottom + b * (top - bottom)) * resolution_;
}

double LikelihoodField::logLikelihood(const std::vector<Eigen::Vector2f>& body, const Pose2& pose,
                                      int stride, int* matched) const {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double scale = -0.5 / (sigma_ * sigma_);
  double sum = 0.0;
  int near = 0;
  for (std::size_t i = 0; i < body.size(); i += static_cast<std::size_t>(stride)) {
    const Eigen::Vector2f& p = body[i];
    const double d = distance(pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y());
    if (d < maxDistance_) ++near;
    sum += scale * d * d;
  }
  if (matched) *matched = near;
  return sum;
}

}  // namespace pfslam
