// Laser-grid correlation: the score peaks at the true offset on a synthetic map, and
// the vector kernel agrees with a direct count.
#include <QtTest>

#include <cmath>

#include "observation/correlation_matcher.h"

using namespace pfslam;

namespace {

// A 6 m × 4 m rectangular room (walls one cell thick, through cell centres so no
// endpoint lies on a cell boundary) in a 5 cm grid with origin (−5, −5), and the scan
// a 360-beam LiDAR at `pose` sees of it (endpoints on the walls, body frame).
struct Room {
  OccupancyGrid grid;
  std::vector<Eigen::Vector2f> scan;
};

Room makeRoom(const Pose2& pose) {
  MappingOptions o;
  o.resolution = 0.05;
  o.initialSize = 10.0;
  Room room{OccupancyGrid(o), {}};
  const double x0 = -2.975, x1 = 3.025, y0 = -1.975, y1 = 2.025;
  for (double x = x0; x <= x1 + 1e-9; x += 0.025) {
    for (double y : {y0, y1}) {
      const auto c = room.grid.cellOf(x, y);
      if (room.grid.state(c.x(), c.y()) != CellState::Occupied)
        room.grid.addLogOdds(c.x(), c.y(), 2.0F);
    }
  }
  for (double y = y0; y <= y1 + 1e-9; y += 0.025) {
    for (double x : {x0, x1}) {
      const auto c = room.grid.cellOf(x, y);
      if (room.grid.state(c.x(), c.y()) != CellState::Occupied)
        room.grid.addLogOdds(c.x(), c.y(), 2.0F);
    }
  }
  for (int i = 0; i < 360; ++i) {
    const double a = pose.theta + i * M_PI / 180.0;
    const double dx = std::cos(a), dy = std::sin(a);
    double t = 1e9;
    if (dx > 1e-9) t = std::min(t, (x1 - pose.x) / dx);
    if (dx < -1e-9) t = std::min(t, (x0 - pose.x) / dx);
    if (dy > 1e-9) t = std::min(t, (y1 - pose.y) / dy);
    if (dy < -1e-9) t = std::min(t, (y0 - pose.y) / dy);
    const Eigen::Vector2d world(pose.x + t * dx, pose.y + t * dy);
    const Eigen::Vector2d body = pose.inverse().transformPoint(world);
    room.scan.emplace_back(body.cast<float>());
  }
  return room;
}

}  // namespace

class TestCorrelation : public QObject {
  Q_OBJECT
 private slots:
  void scorePeaksAtTheTrueOffset() {
    const Pose2 truth{0.3125, -0.2125, 0.2};  // off-axis heading
    Room room = makeRoom(truth);
    CorrelationOptions o;  // 9×9 cells, 5 yaw offsets of 0.5°
    CorrelationMatcher m(o);
    CorrelationWorkspace work;
    // Hypothesis 3 cells left, 2 cells down and 1° off: the best match undoes it.
    const Pose2 guess{truth.x - 0.15, truth.y - 0.10, truth.theta - 2 * o.yawStep};
    const MatchResult r = m.match(room.grid, room.scan, guess, work);
    QCOMPARE(r.dx, 3);
    QCOMPARE(r.dy, 2);
    QCOMPARE(r.yawIndex, 4);
    QVERIFY(std::abs(r.pose.x - truth.x) < 1e-9 && std::abs(r.pose.y - truth.y) < 1e-9);
    QVERIFY(std::abs(r.pose.theta - truth.theta) < 1e-9);
    QVERIFY(r.score >= 0.9 * room.scan.size());  // nearly every endpoint on a wall
  }
  void vectorKernelEqualsADirectCount() {
    const Pose2 truth{0.1, 0.05, -0.4};
    Room room = makeRoom(truth);
    CorrelationMatcher m(CorrelationOptions{});
    CorrelationWorkspace work;
    std::vector<double> window;
    const Pose2 guess{0.13, 0.02, -0.39};
    m.scoreWindow(room.grid, room.scan, guess, work, window);
    const int k = 4;
    for (int dy = -k; dy <= k; ++dy) {
      for (int dx = -k; dx <= k; ++dx) {
        int direct = 0;
        for (const auto& b : room.scan) {
          const Eigen::Vector2d w = guess.transformPoint(b.cast<double>());
          const auto c = room.grid.cellOf(w.x(), w.y());
          if (room.grid.contains(c.x() + dx, c.y() + dy)) {
            direct += room.grid.state(c.x() + dx, c.y() + dy) == CellState::Occupied ? 1 : 0;
          }
        }
        QCOMPARE(window[(dy + k) * 9 + dx + k], double(direct));
      }
    }
  }
  void logOddsScoreAlsoPeaksAtTheTruth() {
    const Pose2 truth{-0.4125, 0.2875, 1.0};
    Room room = makeRoom(truth);
    CorrelationOptions o;
    o.score = CorrelationScore::LogOdds;
    o.yawOffsets = 1;
    CorrelationMatcher m(o);
    CorrelationWorkspace work;
    const MatchResult r =
        m.match(room.grid, room.scan, Pose2{truth.x + 0.1, truth.y, truth.theta}, work);
    QCOMPARE(r.dx, -2);
    QCOMPARE(r.dy, 0);
  }
};

QTEST_GUILESS_MAIN(TestCorrelation)
#include "test_correlation.moc"
