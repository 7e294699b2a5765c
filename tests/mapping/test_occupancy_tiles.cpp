// OccupancyGrid's sparse storage: tiles are allocated only where cells are written (memory
// follows the path, not the bounding box), reads elsewhere are unknown, growth moves no
// tile, and every tile's raster halo mirrors its neighbours exactly (checked against a
// dense reference computed from the log-odds alone); images share the tiles
// (copy-on-write) and a map-only grid keeps the log-odds alone.
#include <QtTest>

#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "mapping/occupancy_grid.h"

using namespace pfslam;

namespace {

using Grid = OccupancyGrid;

// A corridor 3 m wide seen from its centre line: 90 beams (2° apart, all around) that end
// on its two walls, or at 4 m along it (body frame, robot heading along the corridor).
PreparedScan corridorScan() {
  PreparedScan scan;
  for (int i = 0; i < 180; i += 2) {
    const double a = (i - 90) * M_PI / 90.0;
    const double along = std::cos(a), across = std::sin(a);
    const double t = std::abs(across) > 1e-9 ? std::min(4.0, 1.5 / std::abs(across)) : 4.0;
    scan.hits.emplace_back(static_cast<float>(t * along), static_cast<float>(t * across));
  }
  return scan;
}

// Binarised and smoothed values of lattice-relative cell (col, row) from the log-odds
// alone: 1 / 2 on an occupied cell, smoothed 1 next to one (8-neighbourhood), else 0.
int binaryReference(const Grid& g, int col, int row, float occupied) {
  return g.contains(col, row) && g.logOdds(col, row) > occupied ? 1 : 0;
}
int smoothedReference(const Grid& g, int col, int row, float occupied) {
  if (binaryReference(g, col, row, occupied)) return 2;
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      if (binaryReference(g, col + dc, row + dr, occupied)) return 1;
    }
  }
  return 0;
}

float occupiedLogOdds(const MappingOptions& o) {
  return static_cast<float>(std::log(o.occupiedThreshold / (1.0 - o.occupiedThreshold)));
}

}  // namespace

class TestOccupancyTiles : public QObject {
  Q_OBJECT
 private slots:
  void longDiagonalRunAllocatesTilesOnlyAlongThePath() {
    // 600 m along a diagonal corridor: the bounding box is ~425 m × 425 m (72 M cells at
    // 5 cm, ~500 MB as the dense float + three byte rasters of before), the scans see
    // 4 m around the path.
    MappingOptions o;
    const Grid::Tile* none = nullptr;
    Grid g(o);
    const PreparedScan scan = corridorScan();
    const double heading = M_PI / 4, length = 600.0, step = 0.5;
    for (double s = 0.0; s <= length; s += step)
      g.integrate(scan, Pose2{s * std::cos(heading), s * std::sin(heading), heading});
    const double denseBytes = 7.0 * g.width() * g.height();
    QVERIFY2(denseBytes > 4.5e8, qPrintable(QString::number(denseBytes)));
    QVERIFY2(static_cast<double>(g.tileBytes()) < 0.1 * denseBytes,
             qPrintable(QString("%1 tiles, %2 bytes").arg(g.tileCount()).arg(g.tileBytes())));
    // Every allocated tile is near the path: its centre within the scan's reach (4 m),
    // half the tile's diagonal and the halo (whose rasters may allocate a neighbour).
    const double res = g.resolution(), tile = Grid::kTileSide * res;
    const double reach = 4.0 + tile * std::sqrt(0.5) + (Grid::kHalo + 1) * res;
    std::set<const Grid::Tile*> seen;
    for (int row = -Grid::kTileSide; row < g.height() + Grid::kTileSide; row += Grid::kTileSide) {
      for (int col = -Grid::kTileSide; col < g.width() + Grid::kTileSide; col += Grid::kTileSide) {
        const Grid::Tile* t = g.tileOfCell(col, row);
        if (t == none) continue;
        seen.insert(t);
        // Centre of the tile holding (col, row): snap to its corner via the lattice.
        const double x = g.originX() + (col + 0.5) * res, y = g.originY() + (row + 0.5) * res;
        const double along = (x + y) * std::sqrt(0.5), across = (y - x) * std::sqrt(0.5);
        const double clamped = std::clamp(along, 0.0, length);
        const double d = std::hypot(along - clamped, across);
        QVERIFY2(d < reach + tile,
                 qPrintable(QString("tile at %1, %2 is %3 m off").arg(x).arg(y).arg(d)));
      }
    }
    QCOMPARE(seen.size(), g.tileCount());
    // The path's own cells are mapped (free), a cell 50 m off it is unknown.
    const Eigen::Vector2i on = g.cellOf(100.0, 100.0);
    QCOMPARE(g.state(on.x(), on.y()), CellState::Free);
    const Eigen::Vector2i off = g.cellOf(150.0, 50.0);
    QVERIFY(g.contains(off.x(), off.y()));
    QCOMPARE(g.tileOfCell(off.x(), off.y()), none);
  }
  void readsWhereNoTileIsAreUnknown() {
    MappingOptions o;
    o.initialSize = 20.0;
    Grid g(o);
    QCOMPARE(g.tileCount(), std::size_t{0});
    g.addLogOdds(10, 10, 3.0F);
    const std::size_t tiles = g.tileCount();
    QVERIFY(tiles >= 1);
    g.ensureContains(-300.0, -300.0, 300.0, 300.0);  // 12000 × 12000 cells, no new tile
    QCOMPARE(g.tileCount(), tiles);
    const Eigen::Vector2i far = g.cellOf(250.0, -250.0);
    QVERIFY(g.contains(far.x(), far.y()));
    QCOMPARE(g.logOdds(far.x(), far.y()), 0.0F);
    QCOMPARE(g.state(far.x(), far.y()), CellState::Unknown);
    QCOMPARE(int(g.binaryAt(far.x(), far.y())), 0);
    QCOMPARE(int(g.smoothedAt(far.x(), far.y())), 0);
    // A whole window read there (and beyond the grid) is zero.
    for (const Eigen::Vector2i c : {far, Eigen::Vector2i(-500, -500)}) {
      for (bool smoothed : {false, true}) {
        const std::uint8_t* p = g.rasterAt(c.x(), c.y(), smoothed);
        for (int dy = -Grid::kHalo; dy <= Grid::kHalo; ++dy) {
          for (int dx = -Grid::kHalo; dx <= Grid::kHalo; ++dx)
            QCOMPARE(int(p[dy * Grid::kRasterStride + dx]), 0);
        }
      }
    }
    // The toImage copy is unknown there and keeps the written cell.
    const GridImage im = g.toImage();
    QCOMPARE(im.width, g.width());
    QCOMPARE(im.at(far.x(), far.y()), 0.0F);
    const Eigen::Vector2i written = g.cellOf(-10.0 + 10.5 * 0.05, -10.0 + 10.5 * 0.05);
    QCOMPARE(im.at(written.x(), written.y()), 3.0F);
  }
  void imageIsTiledLikeTheGrid() {
    // Two written spots 40 m apart in a grown grid: the image holds their tiles only, and
    // its at() and dense() agree with the grid on every cell.
    MappingOptions o;
    o.initialSize = 4.0;
    Grid g(o);
    g.ensureContains(-20.0, -20.0, 20.0, 20.0);
    const Eigen::Vector2i a = g.cellOf(-19.0, -19.0), b = g.cellOf(19.0, 18.0);
    g.addLogOdds(a.x(), a.y(), 2.5F);
    g.addLogOdds(b.x(), b.y(), -1.25F);
    const GridImage im = g.toImage();
    QVERIFY(im.tiled());
    QCOMPARE(im.storedCells(), g.tileCount() * static_cast<std::size_t>(Grid::kTileCells));
    QVERIFY(im.storedCells() < static_cast<std::size_t>(im.width) * im.height / 4);
    const std::vector<float> dense = im.dense();
    QCOMPARE(dense.size(), static_cast<std::size_t>(g.width()) * g.height());
    for (int row = 0; row < g.height(); ++row) {
      for (int col = 0; col < g.width(); ++col) {
        const float expected = g.logOdds(col, row);
        if (im.at(col, row) != expected ||
            dense[static_cast<std::size_t>(row) * g.width() + col] != expected)
          QFAIL(qPrintable(QString("cell %1, %2").arg(col).arg(row)));
      }
    }
    QCOMPARE(im.at(a.x(), a.y()), 2.5F);
    QCOMPARE(im.at(b.x(), b.y()), -1.25F);
  }
  void growthMovesNoTileAndCopiesNoCell() {
    MappingOptions o;
    o.initialSize = 10.0;
    Grid g(o);
    g.addLogOdds(3, 4, 1.5F);
    const Grid::Tile* before = g.tileOfCell(3, 4);
    const float* cell = before->logOdds->data();
    const double x = g.originX() + 3.5 * g.resolution(), y = g.originY() + 4.5 * g.resolution();
    const std::size_t tiles = g.tileCount();
    g.ensureContains(-80.0, -60.0, 1.0, 1.0);  // grows to the left and down: the origin moves
    const Eigen::Vector2i moved = g.cellOf(x, y);
    QVERIFY(moved.x() > 3 && moved.y() > 4);
    QCOMPARE(g.tileOfCell(moved.x(), moved.y()), before);  // the same tile, not a copy
    QCOMPARE(g.tileOfCell(moved.x(), moved.y())->logOdds->data(), cell);
    QCOMPARE(g.tileCount(), tiles);
    QCOMPARE(g.logOdds(moved.x(), moved.y()), 1.5F);
    QCOMPARE(int(g.binaryAt(moved.x(), moved.y())), 1);
    QCOMPARE(int(g.smoothedAt(moved.x() + 1, moved.y() + 1)), 1);
  }
  void haloesMirrorNeighboursExactly() {
    // Random scans from poses around a tile corner, with hits and clears on both sides of
    // the tile borders, then random clears (cells flip back): every raster value
    // readable from any cell's tile (±kHalo) equals the dense reference.
    MappingOptions o;
    o.initialSize = 4.0;
    Grid g(o);
    const float occupied = occupiedLogOdds(o);
    const double res = g.resolution();
    // World point of a lattice tile corner near the origin: cell (0, 0) is lattice cell
    // (−40, −40) for a 4 m grid at 5 cm, so lattice 0 is 40 cells up and right.
    const double cornerX = g.originX() + 40 * res, cornerY = g.originY() + 40 * res;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int scanIndex = 0; scanIndex < 60; ++scanIndex) {
      PreparedScan scan;
      for (int i = 0; i < 60; ++i) {
        const double r = 0.3 + 2.4 * (0.5 + 0.5 * u(rng)), a = M_PI * u(rng);
        (i % 4 == 0 ? scan.clearRays : scan.hits)
            .emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)));
      }
      g.integrate(scan, Pose2{cornerX + 1.5 * u(rng), cornerY + 1.5 * u(rng), M_PI * u(rng)});
    }
    for (int i = 0; i < 400; ++i) {  // flips back to free near the corner
      const Eigen::Vector2i c = g.cellOf(cornerX + 2.0 * u(rng), cornerY + 2.0 * u(rng));
      if (g.contains(c.x(), c.y())) g.addLogOdds(c.x(), c.y(), -3.0F);
    }
    int occupiedCells = 0;
    for (int row = 0; row < g.height(); ++row) {
      for (int col = 0; col < g.width(); ++col) occupiedCells += g.binaryAt(col, row);
    }
    QVERIFY2(occupiedCells > 200, qPrintable(QString::number(occupiedCells)));
    const Eigen::Vector2i corner = g.cellOf(cornerX + 0.5 * res, cornerY + 0.5 * res);
    const int span = Grid::kTileSide / 2;
    for (int row = corner.y() - span; row < corner.y() + span; row += 3) {
      for (int col = corner.x() - span; col < corner.x() + span; col += 3) {
        const std::uint8_t* binary = g.rasterAt(col, row, false);
        const std::uint8_t* smoothed = g.rasterAt(col, row, true);
        for (int dy = -Grid::kHalo; dy <= Grid::kHalo; dy += 2) {
          for (int dx = -Grid::kHalo; dx <= Grid::kHalo; ++dx) {
            const int at = dy * Grid::kRasterStride + dx;
            if (binary[at] != binaryReference(g, col + dx, row + dy, occupied) ||
                smoothed[at] != smoothedReference(g, col + dx, row + dy, occupied)) {
              QFAIL(qPrintable(QString("cell %1, %2 read from %3, %4: %5/%6 vs %7/%8")
                                   .arg(col + dx)
                                   .arg(row + dy)
                                   .arg(col)
                                   .arg(row)
                                   .arg(binary[at])
                                   .arg(smoothed[at])
                                   .arg(binaryReference(g, col + dx, row + dy, occupied))
                                   .arg(smoothedReference(g, col + dx, row + dy, occupied))));
            }
          }
        }
      }
    }
  }
  void imageSharesTheTilesAndStaysAsMade() {
    // toImage copies no cell: the image holds the tiles' own log-odds. A later scan
    // copies the tiles it writes first (copy-on-write), so the image keeps the values it
    // was made with and the grid moves on; a tile not written since stays shared.
    MappingOptions o;
    o.initialSize = 4.0;
    Grid g(o);
    g.integrate(corridorScan(), Pose2{0.0, 0.0, 0.0});
    const Eigen::Vector2i farCell = g.cellOf(30.0, 0.0);
    g.ensureContains(29.0, -1.0, 31.0, 1.0);
    g.addLogOdds(g.cellOf(30.0, 0.0).x(), farCell.y(), 1.0F);
    const GridImage im = g.toImage();
    const std::vector<float> before = im.dense();
    for (std::size_t i = 0; i < im.tiles.size(); ++i) {
      const Grid::Tile* t =
          g.tileOfCell(im.tileCol0 + static_cast<int>(i % im.tilesX) * im.tileSide,
                       im.tileRow0 + static_cast<int>(i / im.tilesX) * im.tileSide);
      QCOMPARE(im.tiles[i].get(), t ? t->logOdds.get() : nullptr);
    }
    const Eigen::Vector2i far = g.cellOf(30.0, 0.0);
    const GridImage::TileValues* farTile = g.tileOfCell(far.x(), far.y())->logOdds.get();
    g.integrate(corridorScan(), Pose2{0.2, 0.0, 0.1});  // writes near the origin only
    QVERIFY(im.dense() == before);
    const Eigen::Vector2i wall = g.cellOf(0.5, 1.5);
    QVERIFY(g.logOdds(wall.x(), wall.y()) != im.at(wall.x(), wall.y()));
    QCOMPARE(g.originX(), im.originX);  // no growth: the same cell coordinates
    QCOMPARE(g.originY(), im.originY);
    const int x = wall.x() - im.tileCol0, y = wall.y() - im.tileRow0;
    const auto& shown =
        im.tiles[static_cast<std::size_t>(y / im.tileSide) * im.tilesX + x / im.tileSide];
    QVERIFY(shown);
    QVERIFY(g.tileOfCell(wall.x(), wall.y())->logOdds != shown);       // written: its own copy
    QCOMPARE(g.tileOfCell(far.x(), far.y())->logOdds.get(), farTile);  // not written: shared
    // A new image shows the grid as it is now.
    const GridImage now = g.toImage();
    QCOMPARE(now.at(wall.x(), wall.y()), g.logOdds(wall.x(), wall.y()));
  }
  void mapOnlyGridKeepsTheSameLogOddsWithoutRasters() {
    // Dead reckoning's grid (GridRasters::None): the same log-odds as a matching grid fed
    // the same scans, no raster (every binaryAt / smoothedAt 0) and less than half the
    // bytes per tile.
    MappingOptions o;
    o.initialSize = 4.0;
    Grid kept(o), none(o, {0.0, 0.0}, GridRasters::None);
    QVERIFY(kept.keepsRasters());
    QVERIFY(!none.keepsRasters());
    for (int i = 0; i < 20; ++i) {
      const Pose2 pose{0.3 * i, 0.05 * i, 0.02 * i};
      kept.integrate(corridorScan(), pose);
      none.integrate(corridorScan(), pose);
    }
    QCOMPARE(none.width(), kept.width());
    QCOMPARE(none.originX(), kept.originX());
    int occupied = 0;
    for (int row = 0; row < kept.height(); ++row) {
      for (int col = 0; col < kept.width(); ++col) {
        if (none.logOdds(col, row) != kept.logOdds(col, row) || none.binaryAt(col, row) != 0 ||
            none.smoothedAt(col, row) != 0)
          QFAIL(qPrintable(QString("cell %1, %2").arg(col).arg(row)));
        occupied += kept.binaryAt(col, row);
      }
    }
    QVERIFY(occupied > 100);  // the matching grid's rasters hold the walls
    // The matching grid also allocates the tiles its rasters' halos reach.
    QVERIFY(none.tileCount() <= kept.tileCount());
    QVERIFY2(2 * none.tileBytes() < kept.tileBytes(),
             qPrintable(QString("%1 vs %2 bytes").arg(none.tileBytes()).arg(kept.tileBytes())));
  }
};

QTEST_GUILESS_MAIN(TestOccupancyTiles)
#include "test_occupancy_tiles.moc"
