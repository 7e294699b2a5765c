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

// The near endpoints of a scan by the stamp of the map under them: on map visited within
// the revisit distance (recent), on map visited before it (stale), on map never visited.
struct RevisitCounts {
  static constexpr std::size_t kMinStale = 3;  // endpoints
  std::size_t recent = 0, stale = 0, unvisited = 0;
  // A revisit: leaving what was just visited, the scan runs mostly into old map rather
  // than into new space (at least kMinStale endpoints and `fraction` of the non-recent).
  bool revisit(double fraction) const {
    return stale >= kMinStale &&
           static_cast<double>(stale) >= fraction * static_cast<double>(stale + unvisited);
  }
};

class RevisitStamps {
 public:
  explicit RevisitStamps(double blockSize = 1.6) : blockSize_(blockSize) {}

  void clear() { stamps_.clear(); }
  std::size_t blocks() const { return stamps_.size(); }
  // Stamps the blocks of the `endpoints` (body frame) within `range` metres of the body
  // origin, seen from `bodyPose` (world): near endpoints only, so a block is stamped when
  // the robot is near it, not when it is glimpsed from afar.
  void stamp(const std::vector<Eigen::Vector2f>& endpoints, const Pose2& bodyPose, double stamp,
             double range);
  // The endpoints within `range` (every stride-th) counted by the stamps of their
  // blocks: stale below `before`, recent from it, unvisited where never stamped.
  RevisitCounts count(const std::vector<Eigen::Vector2f>& endpoints, const Pose2& bodyPose,
                      int stride, double before, double range) const;
  // The stamp of the block holding world point (x, y) (metres), +∞ where never stamped.
  float stampAt(double x, double y) const;

 private:
  std::uint64_t blockOf(const Eigen::Vector2f& endpoint, double c, double s,
                        const Pose2& pose) const;

  double blockSize_;  // m
  std::unordered_map<std::uint64_t, float> stamps_;
};

}  // namespace pfslam
