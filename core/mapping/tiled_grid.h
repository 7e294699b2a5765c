#pragma once
// TiledGrid: a log-odds occupancy grid stored copy-on-write in fixed-size tiles, so that
// the per-particle maps of a Rao-Blackwellized particle filter (Grisetti, Stachniss,
// Burgard: "Improved techniques for grid mapping with Rao-Blackwellized particle
// filters", IEEE T-RO 2007) share every tile they have not changed since their common
// ancestor. Copying a TiledGrid copies only its table of tile pointers; a write to a tile
// that another grid also holds (use_count() > 1) clones the tile first, and a write that
// does not change a cell (a clamped log-odds) touches nothing.
//
// Besides the log-odds every cell keeps its distance to the nearest occupied cell
// (a likelihood field, Thrun et al., Probabilistic Robotics §6.4), truncated at
// maxDistance and updated incrementally whenever a cell becomes or stops being occupied.
//
// Frames: world metres; cell (cx, cy) covers [cx·res, (cx+1)·res) × [cy·res, (cy+1)·res)
// (signed indices, no origin to move); tile (tx, ty) holds cells tx·32 … tx·32+31.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "data/map_images.h"
#include "geometry/pose2.h"
#include "mapping/revisit_stamps.h"

namespace pfslam {

struct TiledGridParams {
  double resolution = 0.05;    // metres per cell
  float logOddsHit = 1.3863F;  // added at a beam's endpoint
  float logOddsMiss = 0.4F;    // subtracted along the beam
  float logOddsMin = -5.5452F;
  float logOddsMax = 5.5452F;
  float occupiedLogOdds = 0.619F;  // a cell is occupied above this (logit 0.65)
  double maxDistance = 0.3;        // metres, truncation of the distance field (≤ 15 cells)
};

class TiledGrid {
 public:
  static constexpr int kTileShift = 5;
  static constexpr int kTileSide = 1 << kTileShift;  // 32 cells
  static constexpr int kTileCells = kTileSide * kTileSide;
  static constexpr float kDistanceScale = 16.0F;  // stored distance units per cell
  struct Tile {
    std::array<float, kTileCells> logOdds;
    std::array<std::uint8_t, kTileCells> distance;  // cells · kDistanceScale, truncated
  };

  explicit TiledGrid(const TiledGridParams& params = {});

  const TiledGridParams& params() const { return params_; }
  double resolution() const { return params_.resolution; }
  Eigen::Vector2i cellOf(double x, double y) const;
  // Increases with every change of a cell.
  std::uint64_t revision() const { return revision_; }

  float logOdds(int cx, int cy) const;
  bool occupied(int cx, int cy) const { return logOdds(cx, cy) > params_.occupiedLogOdds; }
  // Distance to the nearest occupied cell centre, in cells, ≤ maxDistanceCells().
  float distanceCells(int cx, int cy) const {
    const Tile* t = tileOfCell(cx, cy);
    return (t ? t->distance[localIndex(cx, cy)] : maxDistanceCode_) / kDistanceScale;
  }
  float maxDistanceCells() const { return maxDistanceCode_ / kDistanceScale; }
  // The tile holding cell (cx, cy), or nullptr where nothing was written (all unknown).
  const Tile* tileOfCell(int cx, int cy) const {
    const int i = tileIndex(cx, cy);
    return i < 0 ? nullptr : tiles_[static_cast<std::size_t>(i)].get();
  }
  // Index of cell (cx, cy) in its tile's arrays.
  static int localIndex(int cx, int cy) {
    return ((cy & (kTileSide - 1)) << kTileShift) | (cx & (kTileSide - 1));
  }
  // Stamp given from now on to every tile that a hit endpoint of integrate() within
  // `range` metres of the body origin falls in, whether or not its cells change (rbpf:
  // metres of odometry travelled; near endpoints only, so a tile is stamped when the robot
  // is near it, not when it is glimpsed from afar, and coming back to a place reveals a
  // revisit). Stamps are kept per grid beside the tile table: stamping a shared tile
  // copies nothing.
  void setWriteStamp(double stamp, double range) {
    writeStamp_ = static_cast<float>(stamp);
    stampRange_ = static_cast<float>(range);
  }
  // The endpoints within `range` metres of the body origin (every stride-th; body frame,
  // seen from `bodyPose`) counted by their tiles' stamps: stale below `before`, recent
  // from it, unvisited where never stamped.
  RevisitCounts revisitCounts(const std::vector<Eigen::Vector2f>& endpoints, const Pose2& bodyPose,
                              int stride, double before, double range) const;
  // The stamp of the tile holding cell (cx, cy): metres of odometry when a near hit
  // endpoint last fell in it, +∞ where none ever did (or outside the table).
  float stampOfCell(int cx, int cy) const;

  // Adds `delta` to a cell (clamped) and keeps the distance field up to date.
  void addLogOdds(int cx, int cy, float delta);
  // Integrates beams seen from `bodyPose` (world): −miss along each ray from `origin`
  // (body frame) to its endpoint (Bresenham, endpoint excluded) and +hit at the endpoint
  // of `hits`; `clearRays` only subtract. Endpoints farther than `hitRange` metres from
  // the origin are cut there and only clear.
  void integrate(const Eigen::Vector2f& origin, const std::vector<Eigen::Vector2f>& hits,
                 const std::vector<Eigen::Vector2f>& clearRays, const Pose2& bodyPose,
                 double hitRange);

  // Tiles allocated in this grid; tiles also held by some other grid (use_count > 1);
  // tiles this grid shares with `other` at the same place.
  std::size_t tileCount() const;
  std::size_t sharedTileCount() const;
  std::size_t tilesSharedWith(const TiledGrid& other) const;
  // Calls fn(const Tile*) for every allocated tile (for memory accounting).
  template <class Fn>
  void forEachTile(Fn&& fn) const {
    for (const auto& t : tiles_)
      if (t) fn(t.get());
  }

  // The allocated area as a GridImage in its tiled form (unknown cells 0).
  GridImage toImage(double occupiedThreshold, double freeThreshold) const;

 private:
  struct Offset {
    int dx, dy;
    std::uint8_t code;  // quantised distance
  };
  // −1 outside the table (arithmetic shift: floor division for negative cells).
  int tileIndex(int cx, int cy) const {
    const int tx = (cx >> kTileShift) - tx0_, ty = (cy >> kTileShift) - ty0_;
    if (tx < 0 || ty < 0 || tx >= tilesX_ || ty >= tilesY_) return -1;
    return ty * tilesX_ + tx;
  }
  Tile& writableTile(int index);
  void setDistance(int cx, int cy, std::uint8_t code);
  // addLogOdds() for a cell the table covers with the distance updates' reach.
  void updateCell(int cx, int cy, float delta);
  void ensureCells(int minCx, int minCy, int maxCx, int maxCy);
  void markOccupied(int cx, int cy);
  void markCleared(int cx, int cy);
  void traceRay(const Eigen::Vector2i& from, const Eigen::Vector2i& to, bool hit);

  TiledGridParams params_;
  std::uint8_t maxDistanceCode_ = 0;
  std::shared_ptr<const std::vector<Offset>> window_;  // offsets within maxDistance
  int tx0_ = 0, ty0_ = 0, tilesX_ = 0, tilesY_ = 0;    // table: tiles tx0 … tx0+tilesX−1
  std::vector<std::shared_ptr<Tile>> tiles_;
  std::vector<float> stamps_;  // per table entry; +∞ until an endpoint stamps it
  std::uint64_t revision_ = 0;
  float writeStamp_ = 0.0F;
  float stampRange_ = 0.0F;  // m
};

}  // namespace pfslam
