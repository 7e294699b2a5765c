#pragma once
// OccupancyGrid: a log-odds occupancy map that grows when the robot leaves it
// (Thrun et al., Probabilistic Robotics §9.2; reports 000–004).
// Frames: world metres; cell (col, row) covers [originX + col·res, +res) ×
// [originY + row·res, +res); row 0 at the lowest y. width() × height() is the bounding
// box of everything integrated (plus the grow margin); growing it moves the origin and
// nothing else.
//
// Storage is sparse: fixed tiles of kTileSide² cells on a lattice fixed at construction,
// allocated on the first write to one of their cells (or to a neighbour whose
// binarised raster reaches into their halo, below). Where no tile exists every cell is
// unknown (log-odds 0, raster 0), so memory follows the mapped area — the cells near
// the robot's path — not the bounding box, and growth copies no cell.
//
// Besides the float log-odds every tile of a matching grid (GridRasters::Kept) keeps a
// binarised copy (1 = occupied, p > occupiedThreshold) and a smoothed copy as uint8
// rasters with a halo of kHalo cells on every side that mirrors its neighbours' cells,
// so scan matching can read a fixed-size window (up to kHalo cells around a cell)
// contiguously from the tile of the window's centre, without bounds checks or tile
// look-ups per cell. A map-only grid (GridRasters::None: dead reckoning's, never
// matched against) keeps the log-odds alone, 64 KiB per tile instead of 144 KiB, and
// its raster look-ups read the all-zero raster.
//
// A tile's log-odds are shared with the GridImages made from the grid (toImage copies
// no cell) and copied on the tile's next write (copy-on-write), so an image never
// changes under its reader and a snapshot costs memory only for the tiles written
// after it.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "data/map_images.h"
#include "geometry/pose2.h"
#include "mapping/mapping_options.h"
#include "mapping/prepared_scan.h"

namespace pfslam {

enum class CellState { Free, Unknown, Occupied };
// Whether a grid keeps the binarised and smoothed rasters scan matching reads.
enum class GridRasters { Kept, None };

class OccupancyGrid {
 public:
  static constexpr int kTileShift = 7;
  static constexpr int kTileSide = 1 << kTileShift;  // 128 cells
  static constexpr int kTileCells = kTileSide * kTileSide;
  // Raster cells mirrored from the neighbouring tiles on every side: the correlation
  // window's largest half-width (24 cells) and the 16-byte row reads of its SIMD kernel.
  static constexpr int kHalo = 24;
  static constexpr int kRasterStride = kTileSide + 2 * kHalo;  // bytes per raster row
  static constexpr int kRasterCells = kRasterStride * kRasterStride;
  struct TileRasters {
    std::array<std::uint8_t, kTileCells> occupiedAround{};  // occupied cells in each 3×3 block
    std::array<std::uint8_t, kRasterCells> raster{};        // binarised, with the halo
    std::array<std::uint8_t, kRasterCells> smoothed{};      // smoothedAt values, with the halo
  };
  struct Tile {
    // kTileCells log-odds, row-major, kTileSide per row; shared with images.
    std::shared_ptr<GridImage::TileValues> logOdds;
    bool shared = false;                   // an image holds logOdds: copy before writing
    std::unique_ptr<TileRasters> rasters;  // nullptr on a map-only grid
  };

  explicit OccupancyGrid(const MappingOptions& options = {},
                         const Eigen::Vector2d& centre = {0.0, 0.0},
                         GridRasters rasters = GridRasters::Kept);

  double resolution() const { return resolution_; }
  double originX() const { return originX_; }
  double originY() const { return originY_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Increases by one with every change of the cells or the geometry.
  std::uint64_t revision() const { return revision_; }

  // Cell of a world point (may lie outside the grid).
  Eigen::Vector2i cellOf(double x, double y) const;
  bool contains(int col, int row) const {
    return col >= 0 && row >= 0 && col < width_ && row < height_;
  }
  float logOdds(int col, int row) const;  // 0 where no tile holds the cell
  double probability(int col, int row) const;
  CellState state(int col, int row) const;

  // Adds `delta` to one cell of the grid (clamped) and refreshes its binarised value.
  void addLogOdds(int col, int row, float delta);
  // Grows the grid (by the grow margin, in whole cells, existing cells unchanged) until
  // the world box [minX, maxX] × [minY, maxY] fits.
  void ensureContains(double minX, double minY, double maxX, double maxY);

  // Integrates a prepared scan seen from `bodyPose` (world frame): −logOddsMiss along
  // every ray (Bresenham, endpoint excluded), +logOddsHit at every hit endpoint;
  // clear rays only subtract. Grows the grid first when needed.
  void integrate(const PreparedScan& scan, const Pose2& bodyPose);

  // Binarised value of cell (col, row), any col and row: 1 occupied, 0 otherwise.
  std::uint8_t binaryAt(int col, int row) const { return *rasterAt(col, row, false); }
  // Smoothed binarised value (any col and row): 2 for an occupied cell, 1 for a cell next
  // to one (8-neighbourhood), 0 elsewhere — the binary map convolved with a small tent,
  // so that correlation scores fall off over a cell instead of stepping (a cheap
  // likelihood field, Thrun et al., Probabilistic Robotics §6.4). Kept up to date
  // incrementally when a cell's binary value flips.
  std::uint8_t smoothedAt(int col, int row) const { return *rasterAt(col, row, true); }
  // Address of cell (col, row) in the binarised (or smoothed) raster of the tile holding
  // it — a shared all-zero raster where there is none — with rows kRasterStride bytes
  // apart; every cell up to kHalo cells away in x and y may be read from it.
  const std::uint8_t* rasterAt(int col, int row, bool smoothed) const {
    return rasterTable(smoothed).at(col, row);
  }
  // The same look-up with the table's fields at hand, for inner loops (the matcher):
  // entry (tx − x0, ty − y0) is the binarised or smoothed raster of lattice tile (tx, ty),
  // the all-zero raster where no tile is.
  struct RasterTable {
    const std::uint8_t* const* rasters;
    const std::uint8_t* zero;
    int colBase, rowBase, x0, y0;
    unsigned nx, ny;
    const std::uint8_t* at(int col, int row) const {
      const int X = col + colBase, Y = row + rowBase;
      const unsigned tx = static_cast<unsigned>((X >> kTileShift) - x0);
      const unsigned ty = static_cast<unsigned>((Y >> kTileShift) - y0);
      const std::uint8_t* base = tx < nx && ty < ny ? rasters[ty * nx + tx] : zero;
      return base + rasterIndex(X & (kTileSide - 1), Y & (kTileSide - 1));
    }
  };
  RasterTable rasterTable(bool smoothed) const {
    return {(smoothed ? smoothedTable_ : binaryTable_).data(),
            zeroRaster_,
            colBase_,
            rowBase_,
            tableX0_,
            tableY0_,
            static_cast<unsigned>(tablesX_),
            static_cast<unsigned>(tablesY_)};
  }

  // Allocated tiles and their bytes (cells and rasters; the tile table and copies held
  // by images are not counted).
  std::size_t tileCount() const { return owned_.size(); }
  std::size_t tileBytes() const;
  bool keepsRasters() const { return keepRasters_; }
  // The tile holding cell (col, row), or nullptr where none was allocated.
  const Tile* tileOfCell(int col, int row) const;

  // An image for views and export, tiled like the grid: it shares the allocated tiles'
  // log-odds (copy-on-write, above), so it costs no cell copy and stays as it was made.
  GridImage toImage() const;

 private:
  // Cells are addressed on the fixed lattice (X, Y) = (col + colBase_, row + rowBase_);
  // tile (X >> kTileShift, Y >> kTileShift) holds them.
  static int localIndex(int lx, int ly) { return ly * kTileSide + lx; }
  static int rasterIndex(int lx, int ly) { return (ly + kHalo) * kRasterStride + lx + kHalo; }
  Tile* findTile(int X, int Y) const {  // nullptr outside the table or not allocated
    const unsigned tx = static_cast<unsigned>((X >> kTileShift) - tableX0_);
    const unsigned ty = static_cast<unsigned>((Y >> kTileShift) - tableY0_);
    if (tx >= static_cast<unsigned>(tablesX_) || ty >= static_cast<unsigned>(tablesY_))
      return nullptr;
    return tiles_[static_cast<std::size_t>(ty) * tablesX_ + tx];
  }
  Tile& tileForWrite(int X, int Y);  // allocates (ResourceError on bad_alloc)
  // Covers the tiles of the grid's cells and of kHalo + 1 cells around them.
  void resizeTable();
  // Writes the binarised (or smoothed) value of lattice cell (X, Y) into its tile and
  // into the halos of the neighbouring tiles that mirror it.
  void setRaster(int X, int Y, std::uint8_t value, bool smoothed);
  void addLattice(int X, int Y, float delta);
  void updateCell(Tile& tile, int X, int Y, float delta);  // (X, Y) in `tile`
  // The tile's log-odds for writing: its own copy first when an image shares them.
  static float* writableLogOdds(Tile& tile);
  // Adds `delta` (±1) to the occupied-neighbour counts around lattice cell (X, Y) and
  // refreshes their smoothed values.
  void updateNeighbourhood(int X, int Y, int delta);
  void integrateRay(const Eigen::Vector2i& from, const Eigen::Vector2i& to, bool hit);

  MappingOptions options_;
  bool keepRasters_;
  double resolution_;
  double originX_ = 0.0, originY_ = 0.0;
  int width_ = 0, height_ = 0;
  int colBase_ = 0, rowBase_ = 0;                              // lattice cell of grid cell (0, 0)
  float occupiedLogOdds_;                                      // logit(occupiedThreshold)
  float freeLogOdds_;                                          // logit(freeThreshold)
  int tableX0_ = 0, tableY0_ = 0, tablesX_ = 0, tablesY_ = 0;  // tiles tableX0 … +tablesX−1
  std::vector<std::unique_ptr<Tile>> owned_;                   // every tile, in the order allocated
  std::vector<Tile*> tiles_;  // the table: row-major, nullptr where none
  // The table again as raster addresses (zeroRaster_ where no tile is).
  std::vector<const std::uint8_t*> binaryTable_, smoothedTable_;
  std::uint64_t revision_ = 0;
  static const std::uint8_t* const zeroRaster_;  // kRasterCells zeros: where no tile is
};

}  // namespace pfslam
