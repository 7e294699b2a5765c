#pragma once
// RevisitStamps: when each part of the world was last seen, for the revisit trigger of
// the wide-window match (Olson, ICRA 2009; Hess et al., ICRA 2016 §V: loop closure is a
// match against map made long before). The world is cut into square blocks of
// `blockSize` metres; a scan stamps the blocks its endpoints fall in with a number that
// grows along the run (metres of odometry travelled), and a later scan whose endpoints
// mostly fall on blocks stamped long ago is a revisit. A hash map holds only the blocks
// seen, so it grows with the mapped area, not with the bounding box. "rbpf" keeps the
// same stamps inside each particle's TiledGrid (mapping/tiled_grid.h).
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "geometry/pose2.h"

namespace pfslam {

class RevisitStamps {
 public:
  explicit RevisitStamps(double blockSize = 1.6) : blockSize_(blockSize) {}

  void clear() { stamps_.clear(); }
  std::size_t blocks() const { return stamps_.size(); }
  // Stamps the blocks of `endpoints` (body frame) seen from `bodyPose` (world).
  void stamp(const std::vector<Eigen::Vector2f>& endpoints, const Pose2& bodyPose, double stamp);
  // Fraction of the endpoints (every stride-th) that fall on blocks stamped below
  // `before`; blocks never seen are not stale (0 for no endpoints).
  double staleFraction(const std::vector<Eigen::Vector2f>& endpoints, const Pose2& bodyPose,
                       int stride, double before) const;

 private:
  std::uint64_t blockOf(const Eigen::Vector2f& endpoint, double c, double s,
                        const Pose2& pose) const;

  double blockSize_;  // m
  std::unordered_map<std::uint64_t, float> stamps_;
};

}  // namespace pfslam
