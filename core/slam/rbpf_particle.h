#pragma once
// One particle of the "rbpf" engine (its state; the log weight is kept by the filter
// skeleton, filter/particle_filter.h): its pose at the last filter update, its own map (tiled,
// copy-on-write: copies after resampling share every tile) and its path as a parent-linked chain of
// poses, one node per filter update, shared with the ancestors it descends from (copying a particle
// copies one pointer).
#include <cstddef>
#include <memory>
#include <vector>

#include "geometry/pose2.h"
#include "mapping/tiled_grid.h"

namespace pfslam {

struct PathNode {
  Pose2 pose;              // world pose at filter update `update`
  std::size_t update = 0;  // ordinal of the filter update (0 = the first scan)
  std::shared_ptr<const PathNode> parent;

  PathNode(const Pose2& p, std::size_t u, std::shared_ptr<const PathNode> up)
      : pose(p), update(u), parent(std::move(up)) {}
  // Unlinks the chain iteratively: a long path must not destroy itself recursively.
  ~PathNode() {
    std::shared_ptr<const PathNode> next = std::move(parent);
    while (next && next.use_count() == 1) {
      std::shared_ptr<const PathNode> after = std::move(const_cast<PathNode&>(*next).parent);
      next = std::move(after);
    }
  }
  PathNode(const PathNode&) = delete;
  PathNode& operator=(const PathNode&) = delete;
};

// Poses of the chain ending at `last`, oldest first (index = update ordinal).
inline std::vector<Pose2> pathPoses(const std::shared_ptr<const PathNode>& last) {
  std::vector<Pose2> poses(last ? last->update + 1 : 0);
  for (const PathNode* n = last.get(); n; n = n->parent.get()) poses[n->update] = n->pose;
  return poses;
}

struct RbpfParticle {
  Pose2 pose;  // world, at the last filter update
  TiledGrid map;
  std::shared_ptr<const PathNode> path;
};

}  // namespace pfslam
