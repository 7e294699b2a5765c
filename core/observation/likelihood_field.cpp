#include "observation/likelihood_field.h"

#include <cmath>

namespace pfslam {

LikelihoodField::LikelihoodField(const TiledGrid& grid, double sigma)
    : grid_(grid),
      sigma_(sigma),
      inverseResolution_(1.0 / grid.resolution()),
      resolution_(grid.resolution()),
      maxDistance_(grid.maxDistanceCells() * grid.resolution()) {}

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
