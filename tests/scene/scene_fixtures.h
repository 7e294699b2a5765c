#pragma once
// Hand-built, deterministic scene inputs for the scene tests (no random numbers, no
// dataset): a known occupancy grid, straight trajectories, a small run history.
#include <memory>

#include <opencv2/core.hpp>

#include "scene/map_scene.h"
#include "slam/run_history.h"
#include "slam/snapshot.h"

namespace pfslam::test {

// Log-odds used by the fixtures: free, occupied, unknown.
inline constexpr float kFree = -4.0f, kOccupied = 4.0f, kUnknown = 0.0f;

// 100 × 100 cells of 0.1 m from (0, 0): free for x < 6 m, unknown for x ≥ 6 m, and an
// occupied block over x, y ∈ [2, 4) m.
std::shared_ptr<GridImage> makeBlockGrid();

// A "pf" snapshot over makeBlockGrid() with a trajectory along y = 8.5 m from x = 0.5
// to 5.5 m, no particles, no scan.
std::shared_ptr<Snapshot> makeBlockSnapshot();

// A 10 m × 8 m room (walls, a pillar) seen by a robot driving a loop: PF and DR
// snapshots (DR drifts), ground truth, particles with smooth weights, a scan.
struct RoomRun {
  std::shared_ptr<Snapshot> primary, compared;
  std::shared_ptr<GroundTruth> groundTruth;
  RunHistory primaryHistory, comparedHistory;
};
RoomRun makeRoomRun();

// Pixel (column, row; row 0 at the top) of world point (x, y) after
// MapScene::fitCamera(bounds) in a width × height viewport (fitCamera2d's margin 0.04).
cv::Point worldToPixel(const Bounds2& bounds, int width, int height, double x, double y);

// Scene options with only the grid and trajectories (no overlays), for pixel tests.
SceneOptions plainOptions();

// Max channel difference between an RGB pixel and a colour in [0, 1].
int colourDistance(const cv::Vec3b& rgb, const Rgb& colour);

}  // namespace pfslam::test
