#include "filter/local_mean.h"

#include "geometry/angle.h"

namespace pfslam {

Pose2 localMean(const std::vector<Pose2>& poses, const std::vector<double>& weights,
                std::size_t best, double radius) {
  const Pose2& b = poses[best];
  if (radius <= 0.0) return b;
  const double r2 = radius * radius;
  double sum = 0.0, dx = 0.0, dy = 0.0, dtheta = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double ex = poses[i].x - b.x, ey = poses[i].y - b.y;
    if (ex * ex + ey * ey > r2) continue;
    const double w = weights[i];
    sum += w;
    dx += w * ex;
    dy += w * ey;
    dtheta += w * wrapAngle(poses[i].theta - b.theta);
  }
  if (!(sum > 0.0)) return b;
  return {b.x + dx / sum, b.y + dy / sum, wrapAngle(b.theta + dtheta / sum)};
}

}  // namespace pfslam
