// Bresenham rays, log-odds updates with clamping, thresholds and grid growth.
#include <QtTest>

#include <cmath>
#include <utility>
#include <vector>

#include "mapping/bresenham.h"
#include "mapping/occupancy_grid.h"

using namespace pfslam;

namespace {

std::vector<std::pair<int, int>> line(int x0, int y0, int x1, int y1) {
  std::vector<std::pair<int, int>> cells;
  bresenhamLine(x0, y0, x1, y1, [&](int x, int y) { cells.emplace_back(x, y); });
  return cells;
}

MappingOptions smallGrid() {
  MappingOptions o;
  o.resolution = 0.1;
  o.initialSize = 2.0;  // 20 × 20 cells, origin (−1, −1)
  o.growMargin = 1.0;
  return o;
}

}  // namespace

class TestOccupancyGrid : public QObject {
  Q_OBJECT
 private slots:
  void bresenhamKnownSegments() {
    using C = std::vector<std::pair<int, int>>;
    QCOMPARE(line(0, 0, 3, 0), (C{{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
    QCOMPARE(line(0, 0, 3, 3), (C{{0, 0}, {1, 1}, {2, 2}, {3, 3}}));
    // Exact midpoints (y = 0.5 at x = 1, y = 1.5 at x = 3) step towards the end point.
    QCOMPARE(line(0, 0, 4, 2), (C{{0, 0}, {1, 1}, {2, 1}, {3, 2}, {4, 2}}));
    QCOMPARE(line(0, 0, 5, 2), (C{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}}));
    QCOMPARE(line(0, 0, -2, 5), (C{{0, 0}, {0, 1}, {-1, 2}, {-1, 3}, {-2, 4}, {-2, 5}}));
    QCOMPARE(line(2, 2, 2, 2), (C{{2, 2}}));
  }
  void logOddsHitsMissesAndClamping() {
    MappingOptions o = smallGrid();
    o.logOddsMax = 3.0;
    o.logOddsMin = -2.0;
    OccupancyGrid g(o);
    QCOMPARE(g.width(), 20);
    QCOMPARE(g.originX(), -1.0);
    // One beam from (0.05, 0.05) along +x hitting at x = 0.55: cells 10…14 of row 10
    // are traversed, cell 15 is the hit.
    PreparedScan scan;
    scan.origin = {0.05F, 0.05F};
    scan.hits = {{0.55F, 0.05F}};
    g.integrate(scan, Pose2{});
    const float l4 = static_cast<float>(std::log(4.0));
    QCOMPARE(g.logOdds(15, 10), l4);
    for (int c = 10; c < 15; ++c) QCOMPARE(g.logOdds(c, 10), -l4);
    QCOMPARE(g.logOdds(16, 10), 0.0F);
    QCOMPARE(g.state(15, 10), CellState::Occupied);
    QCOMPARE(g.state(12, 10), CellState::Free);
    QCOMPARE(g.state(16, 10), CellState::Unknown);
    QVERIFY(std::abs(g.probability(15, 10) - 0.8) < 1e-6);  // logistic(log 4) = 0.8
    // Three more hits clamp at logOddsMax = 3; misses clamp at −2.
    for (int i = 0; i < 3; ++i) g.integrate(scan, Pose2{});
    QCOMPARE(g.logOdds(15, 10), 3.0F);
    QCOMPARE(g.logOdds(12, 10), -2.0F);
    // The binarised raster follows.
    QCOMPARE(int(g.binaryAt(15, 10)), 1);
    QCOMPARE(int(g.binaryAt(12, 10)), 0);
  }
  void grazingRaySparesTheWallNearItsEnd() {
    // test_rbpf_tiled_grid's scene on the pf engine's grid: a wall along y = 0.5 m mapped
    // square-on, then three beams at 3° incidence onto it at x = 10 m. The wall's cells
    // among the ray's last hitGuardCells (6) keep their hit; without the guard the misses
    // erase them (1.39 - 3 × 0.4 below the occupied threshold).
    for (const int guard : {0, 6}) {
      MappingOptions o;
      o.resolution = 0.05;
      o.initialSize = 30.0;  // origin (-15, -15): the whole scene, no growth
      o.logOddsMiss = 0.4;
      o.hitGuardCells = guard;
      OccupancyGrid g(o);
      for (int i = 150; i <= 205; ++i) {
        PreparedScan square;
        const float x = static_cast<float>((i + 0.5) * o.resolution);
        square.origin = {x, 0.0F};
        square.hits = {{x, 0.52F}};
        g.integrate(square, Pose2{});
      }
      PreparedScan grazing;
      grazing.origin = {0.0F, 0.0F};
      grazing.hits = {{10.01F, 0.52F}};
      const Eigen::Vector2i end = g.cellOf(10.01, 0.52);
      QCOMPARE(g.state(end.x() - 5, end.y()), CellState::Occupied);
      for (int i = 0; i < 3; ++i) g.integrate(grazing, Pose2{});
      for (int k = 1; k <= 10; ++k) {
        const bool occupied = g.state(end.x() - k, end.y()) == CellState::Occupied;
        QVERIFY2(occupied == (k <= guard),
                 qPrintable(QString("guard %1, %2 cells before the end").arg(guard).arg(k)));
      }
      QCOMPARE(g.state(end.x(), end.y()), CellState::Occupied);
      const Eigen::Vector2i mid = g.cellOf(5.0, 0.26);
      QVERIFY(g.logOdds(mid.x(), mid.y()) < 0.0F);
    }
  }
  void growthKeepsExistingCells() {
    OccupancyGrid g(smallGrid());
    g.addLogOdds(3, 4, 1.5F);
    const double x = g.originX() + 3.5 * g.resolution(), y = g.originY() + 4.5 * g.resolution();
    g.ensureContains(-5.0, -0.5, 0.5, 7.0);  // far beyond the left and top edges
    QVERIFY(g.width() > 20 && g.height() > 20);
    QVERIFY(g.originX() <= -5.0 && g.originY() <= -1.0);
    const Eigen::Vector2i cell = g.cellOf(x, y);
    QCOMPARE(g.logOdds(cell.x(), cell.y()), 1.5F);
    QCOMPARE(int(g.binaryAt(cell.x(), cell.y())), 1);
    QVERIFY(g.contains(g.cellOf(-5.0, 7.0).x(), g.cellOf(-5.0, 7.0).y()));
    // Origins stay whole multiples of the resolution.
    QVERIFY(std::abs(std::remainder(g.originX(), g.resolution())) < 1e-9);
  }
  void scanBeyondTheGridGrowsIt() {
    OccupancyGrid g(smallGrid());
    PreparedScan scan;
    scan.hits = {{4.0F, 0.0F}};
    g.integrate(scan, Pose2{0.0, 0.0, M_PI / 2});  // beam points to +y: hit at (0, 4)
    const Eigen::Vector2i hit = g.cellOf(0.0, 4.0);
    QVERIFY(g.contains(hit.x(), hit.y()));
    QCOMPARE(g.state(hit.x(), hit.y()), CellState::Occupied);
  }
  void smoothedRasterIsATentAroundOccupiedCells() {
    OccupancyGrid g(smallGrid());
    const auto smoothed = [&](int c, int r) { return int(g.smoothedAt(c, r)); };
    g.addLogOdds(5, 5, 2.0F);  // occupied
    QCOMPARE(smoothed(5, 5), 2);
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if (dr != 0 || dc != 0) QCOMPARE(smoothed(5 + dc, 5 + dr), 1);
      }
    }
    QCOMPARE(smoothed(7, 5), 0);
    QCOMPARE(smoothed(5, 3), 0);
    // A second occupied cell two columns right: the cell between has two occupied
    // neighbours; clearing one of them keeps it at 1, clearing both drops it to 0.
    g.addLogOdds(7, 5, 2.0F);
    QCOMPARE(smoothed(6, 5), 1);
    QCOMPARE(smoothed(8, 5), 1);
    g.addLogOdds(5, 5, -4.0F);    // now free
    QCOMPARE(smoothed(5, 5), 0);  // (7, 5) is two cells away
    QCOMPARE(smoothed(4, 5), 0);
    QCOMPARE(smoothed(6, 5), 1);
    g.addLogOdds(7, 5, -4.0F);
    QCOMPARE(smoothed(6, 5), 0);
    // Cells on the grid's edge spill beyond it without wrapping.
    g.addLogOdds(0, 0, 2.0F);
    QCOMPARE(smoothed(0, 0), 2);
    QCOMPARE(smoothed(1, 1), 1);
    QCOMPARE(smoothed(-1, -1), 1);
    QCOMPARE(smoothed(19, 0), 0);
    // Growth keeps it.
    g.addLogOdds(10, 10, 2.0F);
    const double x = g.originX() + 10.5 * g.resolution(), y = g.originY() + 10.5 * g.resolution();
    g.ensureContains(-4.0, -4.0, 0.0, 0.0);
    const Eigen::Vector2i c = g.cellOf(x, y);
    QCOMPARE(smoothed(c.x(), c.y()), 2);
    QCOMPARE(smoothed(c.x() + 1, c.y() - 1), 1);
    QCOMPARE(smoothed(c.x() + 2, c.y()), 0);
  }
  void imageCopiesGeometryAndValues() {
    OccupancyGrid g(smallGrid());
    g.addLogOdds(2, 3, -0.7F);
    const GridImage im = g.toImage();
    QCOMPARE(im.width, g.width());
    QCOMPARE(im.at(2, 3), -0.7F);
    QCOMPARE(im.originY, g.originY());
  }
};

QTEST_GUILESS_MAIN(TestOccupancyGrid)
#include "test_occupancy_grid.moc"
