#include "eval/trajectory_metrics.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "geometry/angle.h"

namespace pfslam {

std::vector<PosePair> associateByTime(const std::vector<TimedPose>& estimate,
                                      const std::vector<TimedPose>& reference, double tolerance) {
  std::vector<PosePair> pairs;
  if (reference.empty()) return pairs;
  for (const TimedPose& e : estimate) {
    auto it = std::lower_bound(reference.begin(), reference.end(), e.t,
                               [](const TimedPose& p, double t) { return p.t < t; });
    if (it == reference.end() ||
        (it != reference.begin() && e.t - std::prev(it)->t < it->t - e.t)) {
      it = std::prev(it);
    }
    if (std::abs(it->t - e.t) <= tolerance) pairs.push_back({e.pose, it->pose});
  }
  return pairs;
}

Pose2 alignSE2(const std::vector<PosePair>& pairs) {
  if (pairs.empty()) return {};
  Eigen::Vector2d meanE = Eigen::Vector2d::Zero(), meanR = Eigen::Vector2d::Zero();
  for (const auto& p : pairs) {
    meanE += Eigen::Vector2d(p.estimate.x, p.estimate.y);
    meanR += Eigen::Vector2d(p.reference.x, p.reference.y);
  }
  meanE /= static_cast<double>(pairs.size());
  meanR /= static_cast<double>(pairs.size());
  // In 2D the SVD of Umeyama's covariance reduces to the angle of Σ (r·e, e × r).
  double sxx = 0.0, sxy = 0.0;
  for (const auto& p : pairs) {
    const Eigen::Vector2d e = Eigen::Vector2d(p.estimate.x, p.estimate.y) - meanE;
    const Eigen::Vector2d r = Eigen::Vector2d(p.reference.x, p.reference.y) - meanR;
    sxx += e.dot(r);
    sxy += e.x() * r.y() - e.y() * r.x();
  }
  const double theta = std::atan2(sxy, sxx);
  const double c = std::cos(theta), s = std::sin(theta);
  return {meanR.x() - (c * meanE.x() - s * meanE.y()), meanR.y() - (s * meanE.x() + c * meanE.y()),
          theta};
}

TrajectoryError compareTrajectories(const std::vector<TimedPose>& estimate,
                                    const std::vector<TimedPose>& reference, std::size_t delta,
                                    double tolerance) {
  TrajectoryError out;
  const std::vector<PosePair> pairs = associateByTime(estimate, reference, tolerance);
  out.pairs = pairs.size();
  if (pairs.empty()) return out;
  out.alignment = alignSE2(pairs);
  std::vector<double> errors;
  double sumSq = 0.0;
  for (const auto& p : pairs) {
    const Pose2 aligned = out.alignment * p.estimate;
    const double e = std::hypot(aligned.x - p.reference.x, aligned.y - p.reference.y);
    errors.push_back(e);
    sumSq += e * e;
  }
  out.ate = meanStd(errors);
  out.ateRmse = std::sqrt(sumSq / static_cast<double>(pairs.size()));
  double transSq = 0.0, rotSq = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; delta > 0 && i + delta < pairs.size(); ++i, ++n) {
    const Pose2 de = Pose2::between(pairs[i].estimate, pairs[i + delta].estimate);
    const Pose2 dr = Pose2::between(pairs[i].reference, pairs[i + delta].reference);
    const Pose2 e = dr.inverse() * de;
    transSq += e.x * e.x + e.y * e.y;
    rotSq += radToDeg(e.theta) * radToDeg(e.theta);
  }
  if (n > 0) {
    out.rpeTransRmse = std::sqrt(transSq / static_cast<double>(n));
    out.rpeRotRmseDeg = std::sqrt(rotSq / static_cast<double>(n));
  }
  return out;
}

}  // namespace pfslam
