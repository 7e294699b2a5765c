#include "mapping/tiled_grid.h"

#include "mapping/bresenham.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace pfslam {
namespace {

int floorDivTile(int c) {
  return c >> TiledGrid::kTileShift;  // arithmetic shift: floor division for negatives
}

}  // namespace

TiledGrid::TiledGrid(const TiledGridParams& params) : params_(params) {
  const double cells = std::clamp(params.maxDistance / params.resolution, 0.0, 15.0);
  maxDistanceCode_ = static_cast<std::uint8_t>(std::lround(cells * kDistanceScale));
  // Offsets within the truncation radius, nearest first, so that the first occupied
  // cell met in this order is the nearest one.
  auto window = std::make_shared<std::vector<Offset>>();
  const int r = static_cast<int>(std::ceil(cells));
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const double d = std::hypot(dx, dy) * kDistanceScale;
      if (d < maxDistanceCode_) {
        window->push_back({dx, dy, static_cast<std::uint8_t>(std::lround(d))});
      }
    }
  }
  std::stable_sort(window->begin(), window->end(),
                   [](const Offset& a, const Offset& b) { return a.code < b.code; });
  window_ = std::move(window);
}

Eigen::Vector2i TiledGrid::cellOf(double x, double y) const {
  return {static_cast<int>(std::floor(x / params_.resolution)),
          static_cast<int>(std::floor(y / params_.resolution))};
}

float TiledGrid::logOdds(int cx, int cy) const {
  const Tile* t = tileOfCell(cx, cy);
  return t ? t->logOdds[localIndex(cx, cy)] : 0.0F;
}

TiledGrid::Chunk& TiledGrid::writableChunk(int index) {
  auto& slot = chunks_[static_cast<std::size_t>(index >> (2 * kChunkShift))];
  if (!slot) {
    slot = std::make_shared<Chunk>();
    slot->stamps.fill(std::numeric_limits<float>::infinity());
  } else if (slot.use_count() > 1) {
    slot = std::make_shared<Chunk>(*slot);  // copy on write: its tiles are shared now
  } else {
    std::atomic_thread_fence(std::memory_order_acquire);  // as for tiles, below
  }
  return *slot;
}

TiledGrid::Tile& TiledGrid::writableTile(int index) {
  auto& slot = writableChunk(index).tiles[static_cast<std::size_t>(index & (kChunkTiles - 1))];
  if (!slot) {
    slot = std::make_shared<Tile>();
    slot->logOdds.fill(0.0F);
    slot->distance.fill(maxDistanceCode_);
  } else if (slot.use_count() > 1) {
    slot = std::make_shared<Tile>(*slot);  // copy on write
  } else {
    // Sole owner: whatever other grids read from this tile before they let go of it
    // happened before this write.
    std::atomic_thread_fence(std::memory_order_acquire);
  }
  return *slot;
}

void TiledGrid::ensureCells(int minCx, int minCy, int maxCx, int maxCy) {
  const int ax = floorDivTile(minCx), ay = floorDivTile(minCy);
  const int bx = floorDivTile(maxCx), by = floorDivTile(maxCy);
  const bool empty = tilesX_ == 0;
  if (!empty && ax >= tx0_ && ay >= ty0_ && bx < tx0_ + tilesX_ && by < ty0_ + tilesY_) return;
  constexpr int kMargin = 4;  // tiles added on a side that has to grow
  const int nx0 = empty ? ax - kMargin : std::min(tx0_, ax - kMargin);
  const int ny0 = empty ? ay - kMargin : std::min(ty0_, ay - kMargin);
  const int nx1 = empty ? bx + kMargin : std::max(tx0_ + tilesX_ - 1, bx + kMargin);
  const int ny1 = empty ? by + kMargin : std::max(ty0_ + tilesY_ - 1, by + kMargin);
  // In whole chunks, on the chunk lattice: growing moves chunk pointers, never a tile.
  const int cx0 = nx0 >> kChunkShift, cy0 = ny0 >> kChunkShift;
  const int ncx = (nx1 >> kChunkShift) - cx0 + 1, ncy = (ny1 >> kChunkShift) - cy0 + 1;
  std::vector<std::shared_ptr<Chunk>> table(static_cast<std::size_t>(ncx) * ncy);
  const int oldCx0 = tx0_ >> kChunkShift, oldCy0 = ty0_ >> kChunkShift;
  const int oldChunksY = tilesY_ >> kChunkShift;
  for (int cy = 0; cy < oldChunksY; ++cy) {
    for (int cx = 0; cx < chunksX_; ++cx) {
      const auto to = static_cast<std::size_t>(cy + oldCy0 - cy0) * ncx + (cx + oldCx0 - cx0);
      table[to] = std::move(chunks_[static_cast<std::size_t>(cy) * chunksX_ + cx]);
    }
  }
  chunks_.swap(table);
  tx0_ = cx0 << kChunkShift;
  ty0_ = cy0 << kChunkShift;
  chunksX_ = ncx;
  tilesX_ = ncx << kChunkShift;
  tilesY_ = ncy << kChunkShift;
}

void TiledGrid::setDistance(int cx, int cy, std::uint8_t code) {
  const int i = tileIndex(cx, cy);
  const Tile* t = tileAt(i);
  const int li = localIndex(cx, cy);
  if ((t ? t->distance[li] : maxDistanceCode_) == code) return;
  writableTile(i).distance[li] = code;
}

void TiledGrid::markOccupied(int cx, int cy) {
  for (const Offset& o : *window_) {
    const int x = cx + o.dx, y = cy + o.dy;
    const Tile* t = tileAt(tileIndex(x, y));
    if ((t ? t->distance[localIndex(x, y)] : maxDistanceCode_) > o.code) setDistance(x, y, o.code);
  }
}

void TiledGrid::markCleared(int cx, int cy) {
  // Cells whose distance may have come from (cx, cy) look for their nearest occupied cell
  // again (brute force over the window, nearest first).
  for (const Offset& o : *window_) {
    const int x = cx + o.dx, y = cy + o.dy;
    const Tile* t = tileAt(tileIndex(x, y));
    if (!t || t->distance[localIndex(x, y)] != o.code) continue;
    std::uint8_t best = maxDistanceCode_;
    for (const Offset& p : *window_) {
      if (occupied(x + p.dx, y + p.dy)) {
        best = p.code;
        break;
      }
    }
    setDistance(x, y, best);
  }
}

void TiledGrid::addLogOdds(int cx, int cy, float delta) {
  const int r = 2 * static_cast<int>(std::ceil(maxDistanceCells())) + 1;
  ensureCells(cx - r, cy - r, cx + r, cy + r);
  updateCell(cx, cy, delta);
}

void TiledGrid::updateCell(int cx, int cy, float delta) {
  const int i = tileIndex(cx, cy);
  const int li = localIndex(cx, cy);
  const Tile* t = tileAt(i);
  const float old = t ? t->logOdds[li] : 0.0F;
  const float now = std::clamp(old + delta, params_.logOddsMin, params_.logOddsMax);
  if (now == old) return;
  writableTile(i).logOdds[li] = now;
  ++revision_;
  const bool was = old > params_.occupiedLogOdds, is = now > params_.occupiedLogOdds;
  if (is && !was) markOccupied(cx, cy);
  if (was && !is) markCleared(cx, cy);
}

void TiledGrid::traceRay(const Eigen::Vector2i& from, const Eigen::Vector2i& to, bool hit) {
  // bresenham.h's line, walked one tile at a time: the tile is looked up when the line
  // enters it, and a cell that a miss would not change (clamped) is passed by. A cell that
  // changes is written as updateCell() writes it, into the tile made writable for it:
  // from then on the tile is this grid's own, and the distance updates that follow may
  // clone other tiles or chunks but never move it. Same cells, same updates, same order
  // as updateCell() on every cell of the line but its end, except the occupied cells that
  // a hit's guard spares (TiledGridParams::hitGuardCells).
  const int x1 = to.x(), y1 = to.y();
  const float miss = -params_.logOddsMiss;
  const float occupied = params_.occupiedLogOdds;
  const int guard = hit ? params_.hitGuardCells : 0;  // TiledGridParams::hitGuardCells
  BresenhamStepper line(from.x(), from.y(), x1, y1);
  int& x = line.x;
  int& y = line.y;
  while (x != x1 || y != y1) {
    const int index = tileIndex(x, y);
    const int tx = x >> kTileShift, ty = y >> kTileShift;
    const Tile* tile = tileAt(index);
    do {
      const int li = localIndex(x, y);
      const float old = tile ? tile->logOdds[li] : 0.0F;
      const bool spared = old > occupied && std::max(std::abs(x1 - x), std::abs(y1 - y)) <= guard;
      const float now =
          spared ? old : std::clamp(old + miss, params_.logOddsMin, params_.logOddsMax);
      if (now != old) {
        Tile& own = writableTile(index);
        own.logOdds[li] = now;
        tile = &own;
        ++revision_;
        const bool was = old > occupied, is = now > occupied;
        if (is && !was) markOccupied(x, y);
        if (was && !is) markCleared(x, y);
      }
      line.step();
    } while ((x != x1 || y != y1) && (x >> kTileShift) == tx && (y >> kTileShift) == ty);
  }
  if (hit) updateCell(x1, y1, params_.logOddsHit);
}

void TiledGrid::integrate(const Eigen::Vector2f& origin, const std::vector<Eigen::Vector2f>& hits,
                          const std::vector<Eigen::Vector2f>& clearRays, const Pose2& bodyPose,
                          double hitRange) {
  const double c = std::cos(bodyPose.theta), s = std::sin(bodyPose.theta);
  const auto toCell = [&](const Eigen::Vector2f& p) {
    return cellOf(bodyPose.x + c * p.x() - s * p.y(), bodyPose.y + s * p.x() + c * p.y());
  };
  const Eigen::Vector2i from = toCell(origin);
  const auto cut = [&](const Eigen::Vector2f& p, bool& hit) -> Eigen::Vector2f {
    const Eigen::Vector2f ray = p - origin;
    const float length = ray.norm();
    if (length <= hitRange) return p;
    hit = false;
    return origin + ray * static_cast<float>(hitRange / length);
  };
  // Grow the table once for the whole scan (plus the distance updates' reach).
  Eigen::Vector2i lo = from, hi = from;
  std::vector<std::pair<Eigen::Vector2i, bool>> ends;
  ends.reserve(hits.size() + clearRays.size());
  for (const auto* points : {&clearRays, &hits}) {
    for (const auto& p : *points) {
      bool hit = points == &hits;
      const Eigen::Vector2i e = toCell(cut(p, hit));
      ends.emplace_back(e, hit);
      lo = lo.cwiseMin(e);
      hi = hi.cwiseMax(e);
    }
  }
  const int r = 2 * static_cast<int>(std::ceil(maxDistanceCells())) + 1;
  ensureCells(lo.x() - r, lo.y() - r, hi.x() + r, hi.y() + r);
  for (const auto& [end, hit] : ends) traceRay(from, end, hit);
  for (const auto& p : hits) {
    if ((p - origin).norm() > stampRange_) continue;
    const Eigen::Vector2i e = toCell(p);
    const int i = tileIndex(e.x(), e.y());
    if (stampAt(i) != writeStamp_)  // a shared chunk is cloned only for a new stamp
      writableChunk(i).stamps[static_cast<std::size_t>(i & (kChunkTiles - 1))] = writeStamp_;
  }
}

float TiledGrid::stampOfCell(int cx, int cy) const {
  const int i = tileIndex(cx, cy);
  return i < 0 ? std::numeric_limits<float>::infinity() : stampAt(i);
}

float TiledGrid::stampAt(int index) const {
  const Chunk* c = chunks_[static_cast<std::size_t>(index >> (2 * kChunkShift))].get();
  return c ? c->stamps[static_cast<std::size_t>(index & (kChunkTiles - 1))]
           : std::numeric_limits<float>::infinity();
}

RevisitCounts TiledGrid::revisitCounts(const std::vector<Eigen::Vector2f>& endpoints,
                                       const Pose2& bodyPose, int stride, double before,
                                       double range) const {
  const double c = std::cos(bodyPose.theta), s = std::sin(bodyPose.theta);
  RevisitCounts n;
  for (std::size_t i = 0; i < endpoints.size(); i += static_cast<std::size_t>(stride)) {
    const Eigen::Vector2f& p = endpoints[i];
    if (p.norm() > range) continue;
    const Eigen::Vector2i cell =
        cellOf(bodyPose.x + c * p.x() - s * p.y(), bodyPose.y + s * p.x() + c * p.y());
    const float stamp = stampOfCell(cell.x(), cell.y());
    if (std::isinf(stamp))
      ++n.unvisited;
    else if (stamp < before)
      ++n.stale;
    else
      ++n.recent;
  }
  return n;
}

std::size_t TiledGrid::tileCount() const {
  std::size_t n = 0;
  forEachTile([&](const Tile*) { ++n; });
  return n;
}

std::size_t TiledGrid::sharedTileCount() const {
  std::size_t n = 0;
  for (const auto& c : chunks_) {
    if (!c) continue;
    for (const auto& t : c->tiles) n += t && (c.use_count() > 1 || t.use_count() > 1) ? 1 : 0;
  }
  return n;
}

std::size_t TiledGrid::chunkCount() const {
  return static_cast<std::size_t>(
      std::count_if(chunks_.begin(), chunks_.end(), [](const auto& c) { return c != nullptr; }));
}

std::size_t TiledGrid::sharedChunkCount() const {
  return static_cast<std::size_t>(std::count_if(
      chunks_.begin(), chunks_.end(), [](const auto& c) { return c && c.use_count() > 1; }));
}

std::size_t TiledGrid::tilesSharedWith(const TiledGrid& other) const {
  std::size_t n = 0;
  forEachTileAt([&](int tx, int ty, const Tile* mine) {
    if (mine == other.tileOfCell(tx * kTileSide, ty * kTileSide)) ++n;
  });
  return n;
}

GridImage TiledGrid::toImage(double occupiedThreshold, double freeThreshold) const {
  GridImage g;
  g.resolution = params_.resolution;
  g.occupiedThreshold = occupiedThreshold;
  g.freeThreshold = freeThreshold;
  // Bounds of the allocated tiles, lattice tile coordinates.
  int ax = std::numeric_limits<int>::max(), ay = ax;
  int bx = std::numeric_limits<int>::min(), by = bx;
  forEachTileAt([&](int tx, int ty, const Tile*) {
    ax = std::min(ax, tx), ay = std::min(ay, ty), bx = std::max(bx, tx), by = std::max(by, ty);
  });
  if (bx < ax) return g;  // no tile
  g.width = (bx - ax + 1) * kTileSide;
  g.height = (by - ay + 1) * kTileSide;
  g.originX = ax * kTileSide * params_.resolution;
  g.originY = ay * kTileSide * params_.resolution;
  // Tiled like the grid (GridImage's tiled form): a copy of each allocated tile's log-odds.
  g.tileSide = kTileSide;
  g.tilesX = bx - ax + 1;
  g.tilesY = by - ay + 1;
  g.tiles.resize(static_cast<std::size_t>(g.tilesX) * g.tilesY);
  forEachTileAt([&](int tx, int ty, const Tile* t) {
    g.tiles[static_cast<std::size_t>(ty - ay) * g.tilesX + (tx - ax)] =
        std::make_shared<const GridImage::TileValues>(t->logOdds.begin(), t->logOdds.end());
  });
  return g;
}

}  // namespace pfslam
