#include "mapping/revisit_stamps.h"

#include <cmath>
#include <limits>

namespace pfslam {

std::uint64_t RevisitStamps::blockOf(const Eigen::Vector2f& p, double c, double s,
                                     const Pose2& pose) const {
  const double x = pose.x + c * p.x() - s * p.y(), y = pose.y + s * p.x() + c * p.y();
  const auto bx = static_cast<std::int32_t>(std::floor(x / blockSize_));
  const auto by = static_cast<std::int32_t>(std::floor(y / blockSize_));
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(bx)) << 32) |
         static_cast<std::uint32_t>(by);
}

void RevisitStamps::stamp(const std::vector<Eigen::Vector2f>& endpoints, const Pose2& pose,
                          double stamp, double range) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const auto& p : endpoints)
    if (p.norm() <= range) stamps_[blockOf(p, c, s, pose)] = static_cast<float>(stamp);
}

float RevisitStamps::stampAt(double x, double y) const {
  const auto it = stamps_.find(blockOf(Eigen::Vector2f::Zero(), 1.0, 0.0, Pose2{x, y, 0.0}));
  return it == stamps_.end() ? std::numeric_limits<float>::infinity() : it->second;
}

RevisitCounts RevisitStamps::count(const std::vector<Eigen::Vector2f>& endpoints, const Pose2& pose,
                                   int stride, double before, double range) const {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  RevisitCounts n;
  for (std::size_t i = 0; i < endpoints.size(); i += static_cast<std::size_t>(stride)) {
    if (endpoints[i].norm() > range) continue;
    const auto it = stamps_.find(blockOf(endpoints[i], c, s, pose));
    if (it == stamps_.end())
      ++n.unvisited;
    else if (it->second < before)
      ++n.stale;
    else
      ++n.recent;
  }
  return n;
}

}  // namespace pfslam
