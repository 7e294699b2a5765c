#include "mapping/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <new>

#include "common/error.h"
#include "mapping/bresenham.h"

namespace pfslam {
namespace {

constexpr int kTileMask = OccupancyGrid::kTileSide - 1;

float logit(double p) {
  return static_cast<float>(std::log(p / (1.0 - p)));
}

// A std::bad_alloc of the grid's storage, reported with what was being allocated.
[[noreturn]] void throwGridTooLarge(int width, int height, double resolution) {
  throw ResourceError("cannot allocate an occupancy grid of " + std::to_string(width) + " x " +
                      std::to_string(height) + " cells at " + std::to_string(resolution) +
                      " m per cell: coarsen mapping.resolution or lower --max-memory's estimate");
}

// The raster of a place where no tile exists: every cell unknown, no occupied cell.
const std::array<std::uint8_t, OccupancyGrid::kRasterCells> kZeroRaster{};

}  // namespace

const std::uint8_t* const OccupancyGrid::zeroRaster_ = kZeroRaster.data();

OccupancyGrid::OccupancyGrid(const MappingOptions& options, const Eigen::Vector2d& centre,
                             GridRasters rasters)
    : options_(options),
      keepRasters_(rasters == GridRasters::Kept),
      resolution_(options.resolution),
      occupiedLogOdds_(logit(options.occupiedThreshold)),
      freeLogOdds_(logit(options.freeThreshold)) {
  const int side = std::max(1, static_cast<int>(std::ceil(options.initialSize / resolution_)));
  // Origins are whole multiples of the resolution so that grown grids stay aligned.
  colBase_ = static_cast<int>(std::floor(centre.x() / resolution_)) - side / 2;
  rowBase_ = static_cast<int>(std::floor(centre.y() / resolution_)) - side / 2;
  originX_ = (std::floor(centre.x() / resolution_) - side / 2) * resolution_;
  originY_ = (std::floor(centre.y() / resolution_) - side / 2) * resolution_;
  width_ = height_ = side;
  resizeTable();
}

Eigen::Vector2i OccupancyGrid::cellOf(double x, double y) const {
  return {static_cast<int>(std::floor((x - originX_) / resolution_)),
          static_cast<int>(std::floor((y - originY_) / resolution_))};
}

OccupancyGrid::Tile& OccupancyGrid::tileForWrite(int X, int Y) {
  const int tx = (X >> kTileShift) - tableX0_, ty = (Y >> kTileShift) - tableY0_;
  const std::size_t at = static_cast<std::size_t>(ty) * tablesX_ + tx;
  if (!tiles_[at]) {
    try {
      auto tile = std::make_unique<Tile>();
      tile->logOdds = std::make_shared<GridImage::TileValues>(kTileCells, 0.0F);
      if (keepRasters_) tile->rasters = std::make_unique<TileRasters>();
      owned_.reserve(owned_.size() + 1);
      owned_.push_back(std::move(tile));
    } catch (const std::bad_alloc&) {
      throwGridTooLarge(width_, height_, resolution_);
    }
    Tile* t = owned_.back().get();
    tiles_[at] = t;
    binaryTable_[at] = t->rasters ? t->rasters->raster.data() : zeroRaster_;
    smoothedTable_[at] = t->rasters ? t->rasters->smoothed.data() : zeroRaster_;
  }
  return *tiles_[at];
}

float* OccupancyGrid::writableLogOdds(Tile& tile) {
  if (tile.shared) {
    tile.logOdds = std::make_shared<GridImage::TileValues>(*tile.logOdds);
    tile.shared = false;
  }
  return tile.logOdds->data();
}

std::size_t OccupancyGrid::tileBytes() const {
  const std::size_t perTile =
      kTileCells * sizeof(float) + (keepRasters_ ? sizeof(TileRasters) : 0) + sizeof(Tile);
  return owned_.size() * perTile;
}

void OccupancyGrid::resizeTable() {
  const int reach = kHalo + 1;  // cells beyond the grid that its rasters can reach
  const int x0 = (colBase_ - reach) >> kTileShift, y0 = (rowBase_ - reach) >> kTileShift;
  const int x1 = (colBase_ + width_ + reach) >> kTileShift;
  const int y1 = (rowBase_ + height_ + reach) >> kTileShift;
  const int nx = x1 - x0 + 1, ny = y1 - y0 + 1;
  if (x0 == tableX0_ && y0 == tableY0_ && nx == tablesX_ && ny == tablesY_) return;
  std::vector<Tile*> table;
  std::vector<const std::uint8_t*> binary, smoothed;
  try {
    const std::size_t n = static_cast<std::size_t>(nx) * ny;
    table.assign(n, nullptr);
    binary.assign(n, zeroRaster_);
    smoothed.assign(n, zeroRaster_);
  } catch (const std::bad_alloc&) {
    throwGridTooLarge(width_, height_, resolution_);
  }
  // The table only grows, so every tile finds a place; the tiles themselves stay put.
  for (int ty = 0; ty < tablesY_; ++ty) {
    for (int tx = 0; tx < tablesX_; ++tx) {
      Tile* t = tiles_[static_cast<std::size_t>(ty) * tablesX_ + tx];
      if (!t) continue;
      const std::size_t at =
          static_cast<std::size_t>(ty + tableY0_ - y0) * nx + (tx + tableX0_ - x0);
      table[at] = t;
      binary[at] = t->rasters ? t->rasters->raster.data() : zeroRaster_;
      smoothed[at] = t->rasters ? t->rasters->smoothed.data() : zeroRaster_;
    }
  }
  tiles_.swap(table);
  binaryTable_.swap(binary);
  smoothedTable_.swap(smoothed);
  tableX0_ = x0;
  tableY0_ = y0;
  tablesX_ = nx;
  tablesY_ = ny;
}

float OccupancyGrid::logOdds(int col, int row) const {
  const int X = col + colBase_, Y = row + rowBase_;
  const Tile* t = findTile(X, Y);
  return t ? (*t->logOdds)[localIndex(X & kTileMask, Y & kTileMask)] : 0.0F;
}

const OccupancyGrid::Tile* OccupancyGrid::tileOfCell(int col, int row) const {
  return findTile(col + colBase_, row + rowBase_);
}

double OccupancyGrid::probability(int col, int row) const {
  return 1.0 / (1.0 + std::exp(-static_cast<double>(logOdds(col, row))));
}

CellState OccupancyGrid::state(int col, int row) const {
  const float l = logOdds(col, row);
  if (l > occupiedLogOdds_) return CellState::Occupied;
  if (l < freeLogOdds_) return CellState::Free;
  return CellState::Unknown;
}

void OccupancyGrid::addLogOdds(int col, int row, float delta) {
  addLattice(col + colBase_, row + rowBase_, delta);
}

void OccupancyGrid::addLattice(int X, int Y, float delta) {
  updateCell(tileForWrite(X, Y), X, Y, delta);
}

void OccupancyGrid::updateCell(Tile& t, int X, int Y, float delta) {
  const int lx = X & kTileMask, ly = Y & kTileMask;
  float& l = writableLogOdds(t)[localIndex(lx, ly)];
  l = std::clamp(l + delta, static_cast<float>(options_.logOddsMin),
                 static_cast<float>(options_.logOddsMax));
  if (!t.rasters) return;  // a map-only grid
  const std::uint8_t occupied = l > occupiedLogOdds_ ? 1 : 0;
  if (occupied == t.rasters->raster[rasterIndex(lx, ly)]) return;
  setRaster(X, Y, occupied, false);
  updateNeighbourhood(X, Y, occupied ? 1 : -1);
}

void OccupancyGrid::setRaster(int X, int Y, std::uint8_t value, bool smoothed) {
  const int lx = X & kTileMask, ly = Y & kTileMask;
  // The neighbour (in x, in y) whose halo holds this cell, if any: kHalo < kTileSide / 2.
  const int ox = lx < kHalo ? -1 : (lx >= kTileSide - kHalo ? 1 : 0);
  const int oy = ly < kHalo ? -1 : (ly >= kTileSide - kHalo ? 1 : 0);
  for (int sy = 0; sy <= (oy != 0 ? 1 : 0); ++sy) {
    for (int sx = 0; sx <= (ox != 0 ? 1 : 0); ++sx) {
      const int dx = sx * ox, dy = sy * oy;  // tile step; (0, 0) is the cell's own tile
      const int nx = X + dx * kTileSide, ny = Y + dy * kTileSide;  // a cell of that tile
      // A tile exists wherever its rasters hold a non-zero value (created here if not);
      // a zero needs writing only where a tile is.
      Tile* t = (dx == 0 && dy == 0) || value ? &tileForWrite(nx, ny) : findTile(nx, ny);
      if (!t) continue;
      const int at = (ly - dy * kTileSide + kHalo) * kRasterStride + (lx - dx * kTileSide + kHalo);
      (smoothed ? t->rasters->smoothed : t->rasters->raster)[static_cast<std::size_t>(at)] = value;
    }
  }
}

void OccupancyGrid::updateNeighbourhood(int X, int Y, int delta) {
  for (int y = Y - 1; y <= Y + 1; ++y) {
    for (int x = X - 1; x <= X + 1; ++x) {
      Tile& t = tileForWrite(x, y);
      const int lx = x & kTileMask, ly = y & kTileMask;
      TileRasters& r = *t.rasters;
      std::uint8_t& around = r.occupiedAround[localIndex(lx, ly)];
      around = static_cast<std::uint8_t>(around + delta);
      const int at = rasterIndex(lx, ly);
      const std::uint8_t s = r.raster[at] ? 2 : (around > 0 ? 1 : 0);
      if (s != r.smoothed[at]) setRaster(x, y, s, true);
    }
  }
}

void OccupancyGrid::ensureContains(double minX, double minY, double maxX, double maxY) {
  const Eigen::Vector2i lo = cellOf(minX, minY);
  const Eigen::Vector2i hi = cellOf(maxX, maxY);
  if (lo.x() >= 0 && lo.y() >= 0 && hi.x() < width_ && hi.y() < height_) return;
  const int margin = static_cast<int>(std::ceil(options_.growMargin / resolution_));
  const int col0 = lo.x() < 0 ? lo.x() - margin : 0;
  const int row0 = lo.y() < 0 ? lo.y() - margin : 0;
  const int col1 = hi.x() >= width_ ? hi.x() + 1 + margin : width_;
  const int row1 = hi.y() >= height_ ? hi.y() + 1 + margin : height_;
  // Only the geometry moves: the lattice and the tiles on it stay where they are.
  originX_ += col0 * resolution_;
  originY_ += row0 * resolution_;
  colBase_ += col0;
  rowBase_ += row0;
  width_ = col1 - col0;
  height_ = row1 - row0;
  resizeTable();
  ++revision_;
}

void OccupancyGrid::integrateRay(const Eigen::Vector2i& from, const Eigen::Vector2i& to, bool hit) {
  const float miss = -static_cast<float>(options_.logOddsMiss);
  const int guard = hit ? options_.hitGuardCells : 0;  // MappingOptions::hitGuardCells
  // The tile of the previous cell, looked up again only when the ray leaves it (tiles
  // never move, and allocating one does not move the others).
  Tile* tile = nullptr;
  int tileX = 0, tileY = 0;
  bresenhamLine(from.x(), from.y(), to.x(), to.y(), [&](int c, int r) {
    if (c == to.x() && r == to.y()) return;
    const int X = c + colBase_, Y = r + rowBase_;
    if (!tile || (X >> kTileShift) != tileX || (Y >> kTileShift) != tileY) {
      tile = &tileForWrite(X, Y);
      tileX = X >> kTileShift;
      tileY = Y >> kTileShift;
    }
    if (std::max(std::abs(to.x() - c), std::abs(to.y() - r)) <= guard &&
        (*tile->logOdds)[localIndex(X & kTileMask, Y & kTileMask)] > occupiedLogOdds_)
      return;  // spared: inside the beam's footprint on the surface it hit
    updateCell(*tile, X, Y, miss);
  });
  if (hit)
    addLattice(to.x() + colBase_, to.y() + rowBase_, static_cast<float>(options_.logOddsHit));
}

void OccupancyGrid::integrate(const PreparedScan& scan, const Pose2& bodyPose) {
  const double c = std::cos(bodyPose.theta), s = std::sin(bodyPose.theta);
  const auto toWorld = [&](const Eigen::Vector2f& p) {
    return Eigen::Vector2d(bodyPose.x + c * p.x() - s * p.y(), bodyPose.y + s * p.x() + c * p.y());
  };
  const Eigen::Vector2d origin = toWorld(scan.origin);
  Eigen::Vector2d lo = origin, hi = origin;
  for (const auto* points : {&scan.hits, &scan.clearRays}) {
    for (const auto& p : *points) {
      const Eigen::Vector2d w = toWorld(p);
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
  }
  ensureContains(lo.x(), lo.y(), hi.x(), hi.y());
  const Eigen::Vector2i from = cellOf(origin.x(), origin.y());
  for (const auto& p : scan.clearRays) {
    const Eigen::Vector2d w = toWorld(p);
    integrateRay(from, cellOf(w.x(), w.y()), false);
  }
  for (const auto& p : scan.hits) {
    const Eigen::Vector2d w = toWorld(p);
    integrateRay(from, cellOf(w.x(), w.y()), true);
  }
  ++revision_;
}

GridImage OccupancyGrid::toImage() const {
  GridImage g;
  g.originX = originX_;
  g.originY = originY_;
  g.resolution = resolution_;
  g.width = width_;
  g.height = height_;
  // Tiled like the grid, no dense bounding box: each allocated tile's log-odds, shared
  // (the tile is marked so that its next write copies them first; tiles_ holds non-const
  // pointers, so the mark is set from this const member).
  g.tileSide = kTileSide;
  g.tileCol0 = tableX0_ * kTileSide - colBase_;
  g.tileRow0 = tableY0_ * kTileSide - rowBase_;
  g.tilesX = tablesX_;
  g.tilesY = tablesY_;
  g.tiles.resize(tiles_.size());
  for (std::size_t i = 0; i < tiles_.size(); ++i) {
    if (Tile* t = tiles_[i]) {
      g.tiles[i] = t->logOdds;
      t->shared = true;
    }
  }
  g.occupiedThreshold = options_.occupiedThreshold;
  g.freeThreshold = options_.freeThreshold;
  return g;
}

}  // namespace pfslam
