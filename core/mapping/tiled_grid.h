#pragma once
// TiledGrid: a log-odds occupancy grid stored copy-on-write in fixed-size tiles, so that
// the per-particle maps of a Rao-Blackwellized particle filter (Grisetti, Stachniss,
// Burgard: "Improved techniques for grid mapping with Rao-Blackwellized particle
// filters", IEEE T-RO 2007) share every tile they have not changed since their common
// ancestor. The table is two-level: chunks of kChunkSide × kChunkSide tile pointers
// (with their stamps), themselves shared copy-on-write, so copying a TiledGrid copies
// only its table of chunk pointers — one per 256 × 256 cells, not one per tile over the
// bounding box (a 1000 m × 800 m run: 4.9 k entries instead of 312 k per particle). A
// write clones a chunk another grid also holds (use_count() > 1), then a tile that
// another chunk also holds; a write that does not change a cell (a clamped log-odds)
// touches nothing.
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
  int hitGuardCells = 0;           // MappingOptions::hitGuardCells
};

class TiledGrid {
 public:
  static constexpr int kTileShift = 5;
  static constexpr int kTileSide = 1 << kTileShift;  // 32 cells
  static constexpr int kTileCells = kTileSide * kTileSide;
  static constexpr float kDistanceScale = 16.0F;  // stored distance units per cell
  static constexpr int kChunkShift = 3;
  static constexpr int kChunkSide = 1 << kChunkShift;  // 8 × 8 tiles
  static constexpr int kChunkTiles = kChunkSide * kChunkSide;
  struct Tile {
    std::array<float, kTileCells> logOdds;
    std::array<std::uint8_t, kTileCells> distance;  // cells · kDistanceScale, truncated
  };
  struct Chunk {
    std::array<std::shared_ptr<Tile>, kChunkTiles> tiles;  // row-major, nullptr: unknown
    std::array<float, kChunkTiles> stamps;                 // +∞ until an endpoint stamps it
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
    // tileIndex() and tileAt() in one (the likelihood field's inner loops): unsigned
    // compares for the bounds, no index packing.
    const auto tx = static_cast<unsigned>((cx >> kTileShift) - tx0_);
    const auto ty = static_cast<unsigned>((cy >> kTileShift) - ty0_);
    if (tx >= static_cast<unsigned>(tilesX_) || ty >= static_cast<unsigned>(tilesY_))
      return nullptr;
    const Chunk* c =
        chunks_[(ty >> kChunkShift) * static_cast<unsigned>(chunksX_) + (tx >> kChunkShift)].get();
    return c ? c->tiles[((ty & (kChunkSide - 1)) << kChunkShift) | (tx & (kChunkSide - 1))].get()
             : nullptr;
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
  // Chunks allocated in this grid; chunks also held by some other grid; bytes of the
  // chunk-pointer table (what copying the grid copies).
  std::size_t chunkCount() const;
  std::size_t sharedChunkCount() const;
  std::size_t tableBytes() const { return chunks_.size() * sizeof(chunks_[0]); }
  // Calls fn(const Tile*) for every allocated tile (for memory accounting).
  template <class Fn>
  void forEachTile(Fn&& fn) const {
    for (const auto& c : chunks_) {
      if (!c) continue;
      for (const auto& t : c->tiles)
        if (t) fn(t.get());
    }
  }

  // The allocated area as a GridImage in its tiled form (unknown cells 0).
  GridImage toImage(double occupiedThreshold, double freeThreshold) const;

 private:
  struct Offset {
    int dx, dy;
    std::uint8_t code;  // quantised distance
  };
  // The tile of cell (cx, cy) as chunk index · kChunkTiles + index in the chunk; −1
  // outside the table (arithmetic shift: floor division for negative cells).
  int tileIndex(int cx, int cy) const {
    const int tx = (cx >> kTileShift) - tx0_, ty = (cy >> kTileShift) - ty0_;
    if (tx < 0 || ty < 0 || tx >= tilesX_ || ty >= tilesY_) return -1;
    const int chunk = (ty >> kChunkShift) * chunksX_ + (tx >> kChunkShift);
    return (chunk << (2 * kChunkShift)) | ((ty & (kChunkSide - 1)) << kChunkShift) |
           (tx & (kChunkSide - 1));
  }
  const Tile* tileAt(int index) const {
    const Chunk* c = chunks_[static_cast<std::size_t>(index >> (2 * kChunkShift))].get();
    return c ? c->tiles[static_cast<std::size_t>(index & (kChunkTiles - 1))].get() : nullptr;
  }
  float stampAt(int index) const;
  Chunk& writableChunk(int index);  // of tile `index`: allocated or cloned when needed
  // Calls fn(tx, ty, const Tile*) for every allocated tile, (tx, ty) on the tile lattice.
  template <class Fn>
  void forEachTileAt(Fn&& fn) const {
    for (std::size_t ci = 0; ci < chunks_.size(); ++ci) {
      const Chunk* c = chunks_[ci].get();
      if (!c) continue;
      const int x0 = tx0_ + static_cast<int>(ci % chunksX_) * kChunkSide;
      const int y0 = ty0_ + static_cast<int>(ci / chunksX_) * kChunkSide;
      for (int l = 0; l < kChunkTiles; ++l) {
        if (const Tile* t = c->tiles[static_cast<std::size_t>(l)].get())
          fn(x0 + (l & (kChunkSide - 1)), y0 + (l >> kChunkShift), t);
      }
    }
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
  // The table: chunks cx0 … cx0+chunksX−1 (row-major), i.e. tiles tx0 … tx0+tilesX−1
  // with tx0 = cx0 · kChunkSide and tilesX = chunksX · kChunkSide.
  int tx0_ = 0, ty0_ = 0, tilesX_ = 0, tilesY_ = 0;
  int chunksX_ = 0;
  std::vector<std::shared_ptr<Chunk>> chunks_;  // nullptr: no tile, no stamp
  std::uint64_t revision_ = 0;
  float writeStamp_ = 0.0F;
  float stampRange_ = 0.0F;  // m
};

}  // namespace pfslam
