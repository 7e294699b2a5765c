// SnapshotHistory: stride, memory accounting with shared grids, thinning under a budget.
#include <QtTest>

#include "workbench/snapshot_history.h"

using namespace pfslam;

namespace {

// A frame at step `done` with `particles` particles and the given grid.
RunFramePtr makeFrame(std::size_t done, std::size_t particles,
                      std::shared_ptr<const GridImage> grid) {
  auto pf = std::make_shared<Snapshot>();
  pf->engine = "pf";
  pf->particles.resize(particles);
  pf->weights.resize(particles);
  pf->grid = std::move(grid);
  auto frame = std::make_shared<RunFrame>();
  frame->primary = pf;
  frame->done = done;
  return frame;
}

std::shared_ptr<const GridImage> makeGrid(int side) {
  auto grid = std::make_shared<GridImage>();
  grid->width = grid->height = side;
  grid->logOdds.assign(static_cast<std::size_t>(side) * side, 0.0F);
  return grid;
}

}  // namespace

class TestSnapshotHistory : public QObject {
  Q_OBJECT
 private slots:
  void sharedGridCountedOnce() {
    SnapshotHistory history(std::size_t{1} << 30);
    const auto grid = makeGrid(100);  // 40 000 bytes of log-odds
    history.add(makeFrame(0, 10, grid));
    const std::size_t one = history.bytes();
    history.add(makeFrame(1, 10, grid));
    const std::size_t perExtraFrame = history.bytes() - one;
    QVERIFY(one > 40000);
    QVERIFY(perExtraFrame < 40000 / 4);  // the second frame shares the grid
    history.add(makeFrame(2, 10, makeGrid(100)));
    QVERIFY(history.bytes() - one - perExtraFrame > 40000);  // a new grid is counted
    QCOMPARE(history.size(), std::size_t{3});
  }

  void thinsToBudgetAndDoublesStride() {
    // Each frame carries its own 40 kB grid; a 200 kB budget holds at most 4 of them.
    SnapshotHistory history(200000);
    for (std::size_t step = 0; step < 64; ++step) {
      if (history.wants(step)) history.add(makeFrame(step, 10, makeGrid(100)));
      QVERIFY(history.bytes() <= history.budgetBytes());
    }
    QVERIFY(history.stride() >= 16);
    QVERIFY(history.size() >= 2);
    for (std::size_t i = 0; i < history.size(); ++i)
      QCOMPARE(history.at(i)->done % history.stride(), std::size_t{0});
    // Frames stay in step order and evenly spaced.
    for (std::size_t i = 1; i < history.size(); ++i)
      QCOMPARE(history.at(i)->done - history.at(i - 1)->done, history.stride());
  }

  void initialStrideAndLookup() {
    SnapshotHistory history;
    history.clear(5);
    QCOMPARE(history.stride(), std::size_t{5});
    QVERIFY(history.wants(10));
    QVERIFY(!history.wants(11));
    const auto grid = makeGrid(10);
    for (std::size_t step : {0, 5, 10, 15}) history.add(makeFrame(step, 3, grid));
    QCOMPARE(history.indexAtOrBefore(12).value(), std::size_t{2});
    QCOMPARE(history.indexAtOrBefore(15).value(), std::size_t{3});
    QCOMPARE(history.at(9), RunFramePtr());
    history.add(makeFrame(15, 3, grid));  // a repeated step is ignored
    QCOMPARE(history.size(), std::size_t{4});
  }
};

QTEST_GUILESS_MAIN(TestSnapshotHistory)
#include "test_snapshot_history.moc"
