// TiledGrid (mapping/tiled_grid.h): copy-on-write tiles shared between copies, in
// chunks that are shared too (a copy's table grows with the map's extent / 256 cells,
// not per tile), a write in one copy never shows in another, no-op writes clone nothing, and the
// incremental distance field equals a brute-force distance transform after cells are set and
// cleared; the revisit stamps follow the endpoints without cloning tiles.
#include <QtTest>

#include <cmath>
#include <limits>

#include "mapping/tiled_grid.h"

using namespace pfslam;

namespace {

TiledGridParams params() {
  TiledGridParams p;
  p.resolution = 0.05;
  p.maxDistance = 0.3;  // 6 cells
  return p;
}

// Brute force: distance (cells) from (cx, cy) to the nearest occupied cell within the
// truncation window, truncated.
float bruteDistance(const TiledGrid& g, int cx, int cy) {
  const float far = g.maxDistanceCells();
  float best = far;
  const int r = static_cast<int>(std::ceil(far));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (g.occupied(cx + dx, cy + dy)) {
        const float d =
            std::round(std::hypot(dx, dy) * TiledGrid::kDistanceScale) / TiledGrid::kDistanceScale;
        if (d < far) best = std::min(best, d);
      }
  return best;
}

}  // namespace

class TestRbpfTiledGrid : public QObject {
  Q_OBJECT
 private slots:
  void copiesShareTilesUntilWritten() {
    TiledGrid a(params());
    for (int i = -100; i < 100; ++i) a.addLogOdds(i, 3 * i / 4, 1.0F);  // spans several tiles
    const std::size_t tiles = a.tileCount();
    QVERIFY(tiles > 8);
    TiledGrid b = a;
    QCOMPARE(b.tilesSharedWith(a), tiles);
    QCOMPARE(a.sharedTileCount(), tiles);
    // A write in b clones one tile (plus neighbours the distance field reaches); a keeps
    // its value.
    const float before = a.logOdds(500, 500);
    b.addLogOdds(5, 5, 2.0F);
    QCOMPARE(a.logOdds(5, 5), 0.0F);
    QCOMPARE(b.logOdds(5, 5), 2.0F);
    QCOMPARE(a.logOdds(500, 500), before);
    QVERIFY(b.tilesSharedWith(a) >= tiles - 4);
    QVERIFY(b.tilesSharedWith(a) < tiles);
    // a write in a never shows in b
    a.addLogOdds(-50, -37, -3.0F);
    QCOMPARE(b.logOdds(-50, -37), 1.0F);
    QVERIFY(a.logOdds(-50, -37) < 0.0F);
  }
  void copiesShareChunksAndTheTableStaysSmall() {
    // Two places 800 m × 600 m apart: a table of one pointer per tile over that box would
    // be 500 × 375 entries (3.75 MB with the stamps, copied with every particle); the
    // chunk table is 63 × 47 pointers.
    TiledGrid a(params());
    a.addLogOdds(0, 0, 1.0F);
    a.addLogOdds(16000, 12000, 1.0F);
    QVERIFY2(a.tableBytes() < 100 * 1024, qPrintable(QString::number(a.tableBytes())));
    for (int i = 0; i < 2000; i += 7) a.addLogOdds(i, i / 2, 1.0F);  // along a 100 m diagonal
    const std::size_t chunks = a.chunkCount();
    QVERIFY(chunks > 8);
    TiledGrid b = a;
    QCOMPARE(b.sharedChunkCount(), chunks);
    QCOMPARE(b.sharedTileCount(), b.tileCount());
    // A write in b clones its chunk (and one tile); every other chunk stays shared, and
    // the tiles of the cloned chunk that were not written are still a's.
    b.addLogOdds(1003, 490, 0.5F);  // in the tile of (1001, 500)
    QCOMPARE(b.chunkCount(), chunks);
    QCOMPARE(b.sharedChunkCount(), chunks - 1);
    QCOMPARE(b.tilesSharedWith(a), a.tileCount() - 1);
    QCOMPARE(a.logOdds(1003, 490), 0.0F);
    QCOMPARE(b.logOdds(1003, 490), 0.5F);
    // Stamping copies a chunk only for a new stamp.
    b.setWriteStamp(7.0, 100.0);
    const Eigen::Vector2f origin(0.0F, 0.0F);
    b.integrate(origin, {Eigen::Vector2f(0.5F, 0.0F)}, {}, Pose2{600.0, 300.0, 0.0}, 10.0);
    QCOMPARE(b.stampOfCell(b.cellOf(600.5, 300.0).x(), b.cellOf(600.5, 300.0).y()), 7.0F);
    QCOMPARE(a.stampOfCell(a.cellOf(600.5, 300.0).x(), a.cellOf(600.5, 300.0).y()),
             std::numeric_limits<float>::infinity());
  }
  void clampedWritesCloneNothing() {
    TiledGridParams p = params();
    TiledGrid a(p);
    for (int k = 0; k < 20; ++k) a.addLogOdds(10, 10, -1.0F);  // saturates at logOddsMin
    QCOMPARE(a.logOdds(10, 10), p.logOddsMin);
    TiledGrid b = a;
    const auto revision = b.revision();
    b.addLogOdds(10, 10, -1.0F);
    QCOMPARE(b.revision(), revision);
    QCOMPARE(b.tilesSharedWith(a), a.tileCount());
  }
  void distanceFieldFollowsOccupancy() {
    TiledGrid g(params());
    const float far = g.maxDistanceCells();
    QCOMPARE(g.distanceCells(0, 0), far);
    g.addLogOdds(31, 31, 2.0F);  // a tile corner: the field spans four tiles
    QCOMPARE(g.distanceCells(31, 31), 0.0F);
    QCOMPARE(g.distanceCells(34, 35), 5.0F);
    QCOMPARE(g.distanceCells(31 + 7, 31), far);
    g.addLogOdds(36, 31, 2.0F);
    QCOMPARE(g.distanceCells(34, 31), 2.0F);
    // clearing the first cell: its neighbours now measure to the second
    g.addLogOdds(31, 31, -4.0F);
    QVERIFY(!g.occupied(31, 31));
    QCOMPARE(g.distanceCells(31, 31), 5.0F);
    for (int y = 20; y < 45; ++y)
      for (int x = 20; x < 50; ++x) QCOMPARE(g.distanceCells(x, y), bruteDistance(g, x, y));
  }
  void integratedScanMatchesBruteForceField() {
    TiledGrid g(params());
    std::vector<Eigen::Vector2f> hits;
    for (int i = 0; i < 180; ++i) {
      const double a = i * M_PI / 90.0;
      hits.emplace_back(3.0 * std::cos(a), 2.0 * std::sin(a));
    }
    g.integrate(Eigen::Vector2f::Zero(), hits, {}, Pose2{0.3, -0.2, 0.4}, 30.0);
    // a second pass from elsewhere clears some endpoints of the first
    g.integrate(Eigen::Vector2f::Zero(), hits, {}, Pose2{0.5, 0.1, 0.0}, 30.0);
    int occupied = 0;
    for (int y = -80; y < 80; ++y)
      for (int x = -80; x < 80; ++x) {
        occupied += g.occupied(x, y) ? 1 : 0;
        QCOMPARE(g.distanceCells(x, y), bruteDistance(g, x, y));
      }
    QVERIFY(occupied > 100);
    // free space along the rays
    QVERIFY(g.logOdds(g.cellOf(0.4, 0.0).x(), g.cellOf(0.4, 0.0).y()) < 0.0F);
  }
  void hitsBeyondTheRangeOnlyClear() {
    TiledGrid g(params());
    g.integrate(Eigen::Vector2f::Zero(), {Eigen::Vector2f(5.0F, 0.0F)}, {}, Pose2{}, 2.0);
    const Eigen::Vector2i far = g.cellOf(5.0, 0.0), near = g.cellOf(1.5, 0.0);
    QCOMPARE(g.logOdds(far.x(), far.y()), 0.0F);
    QVERIFY(g.logOdds(near.x(), near.y()) < 0.0F);
  }
  void grazingRaySparesTheWallNearItsEnd() {
    // A wall along y = 0.5 m (cell row 10) mapped by beams square to it, then three beams at
    // 3° incidence from the origin onto it at x = 10 m (cell 200): the ray's cells 190-199
    // lie in the wall's row. Without the guard their misses erase the wall there
    // (1.39 - 3 × 0.4 below the occupied threshold 0.62); with hitGuardCells 6 the six cells
    // before the endpoint stay occupied, the four before them take the misses as before,
    // and so does the free space along the ray.
    for (const int guard : {0, 6}) {
      TiledGridParams p = params();
      p.hitGuardCells = guard;
      TiledGrid g(p);
      for (int cx = 150; cx <= 205; ++cx) {
        const float x = static_cast<float>((cx + 0.5) * p.resolution);
        g.integrate({x, 0.0F}, {{x, 0.52F}}, {}, Pose2{}, 30.0);
      }
      QVERIFY(g.occupied(195, 10) && g.occupied(191, 10));
      for (int i = 0; i < 3; ++i) g.integrate({0.0F, 0.0F}, {{10.01F, 0.52F}}, {}, Pose2{}, 30.0);
      for (int cx = 190; cx < 200; ++cx)
        QVERIFY2(
            g.occupied(cx, 10) == (cx >= 200 - guard),
            qPrintable(QString("guard %1, cell %2: %3").arg(guard).arg(cx).arg(g.logOdds(cx, 10))));
      QVERIFY(g.occupied(200, 10));
      QVERIFY(g.logOdds(100, 5) < 0.0F);
    }
  }
  void stampsMarkTilesWhereNearEndpointsFell() {
    // The revisit trigger's stamps (rbpf: metres travelled): kept per grid beside the
    // tile table, set wherever a near hit endpoint falls even when no cell changes.
    TiledGrid g(params());
    const std::vector<Eigen::Vector2f> hits{{2.0F, 0.0F}, {0.0F, 2.0F}};
    g.setWriteStamp(1.0, 10.0);
    for (int k = 0; k < 20; ++k) g.integrate({0.0F, 0.0F}, hits, {}, Pose2{}, 30.0);  // saturate
    QCOMPARE(g.revisitCounts(hits, Pose2{}, 1, 5.0, 10.0).stale, std::size_t(2));     // 1 < 5
    QCOMPARE(g.revisitCounts(hits, Pose2{}, 1, 0.5, 10.0).recent, std::size_t(2));
    QCOMPARE(g.revisitCounts(hits, Pose2{}, 2, 5.0, 10.0).stale, std::size_t(1));  // stride 2
    // Endpoints on space never mapped are unvisited.
    QCOMPARE(g.revisitCounts({{20.0F, 20.0F}}, Pose2{}, 1, 100.0, 40.0).unvisited, std::size_t(1));
    // Seeing the first endpoint again restamps its tile; a copy shares every tile and
    // its stamps, and stamping the copy clones nothing (the cells are saturated).
    TiledGrid copy = g;
    copy.setWriteStamp(10.0, 10.0);
    copy.integrate({0.0F, 0.0F}, {hits[0]}, {}, Pose2{}, 30.0);
    QCOMPARE(copy.tilesSharedWith(g), g.tileCount());
    const RevisitCounts n = copy.revisitCounts(hits, Pose2{}, 1, 5.0, 10.0);
    QCOMPARE(n.recent, std::size_t(1));
    QCOMPARE(n.stale, std::size_t(1));
    QCOMPARE(g.revisitCounts(hits, Pose2{}, 1, 5.0, 10.0).stale, std::size_t(2));  // kept
    // Endpoints farther than the stamp range are mapped but not stamped, and not counted.
    TiledGrid far(params());
    far.setWriteStamp(1.0, 1.0);
    far.integrate({0.0F, 0.0F}, hits, {}, Pose2{}, 30.0);  // both endpoints 2 m away
    QCOMPARE(far.revisitCounts(hits, Pose2{}, 1, 5.0, 10.0).unvisited, std::size_t(2));
    const RevisitCounts none = far.revisitCounts(hits, Pose2{}, 1, 5.0, 1.0);
    QCOMPARE(none.stale + none.recent + none.unvisited, std::size_t(0));
  }
  void imageCoversTheTiles() {
    TiledGrid g(params());
    g.addLogOdds(-40, 70, 1.5F);
    const GridImage img = g.toImage(0.65, 0.35);
    QCOMPARE(img.width % TiledGrid::kTileSide, 0);
    const int col = static_cast<int>(std::floor((-40 * 0.05 + 0.025 - img.originX) / 0.05));
    const int row = static_cast<int>(std::floor((70 * 0.05 + 0.025 - img.originY) / 0.05));
    QCOMPARE(img.at(col, row), 1.5F);
  }
};

QTEST_GUILESS_MAIN(TestRbpfTiledGrid)
#include "test_rbpf_tiled_grid.moc"
