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

// A rectangular room 5 m × 3 m turned by 0.3 rad against the grid, drawn as a smooth
// log-odds field 4·exp(−d²/(2σ²)) of the distance d from each cell centre to the nearest
// wall (σ = 1 cell), so the correlation varies smoothly with sub-cell shifts; and the
// endpoints a 720-beam LiDAR at `pose` sees of it (body frame).
Room makeSmoothTiltedRoom(const Pose2& pose) {
  MappingOptions o;
  o.resolution = 0.05;
  o.initialSize = 10.0;
  Room room{OccupancyGrid(o), {}};
  const Pose2 roomFrame{0.07, -0.03, 0.3};  // room frame in the world
  const double hx = 2.5, hy = 1.5;          // half sides (m)
  const Pose2 toRoom = roomFrame.inverse();
  for (int row = 0; row < room.grid.height(); ++row) {
    for (int col = 0; col < room.grid.width(); ++col) {
      const Eigen::Vector2d centre(room.grid.originX() + (col + 0.5) * o.resolution,
                                   room.grid.originY() + (row + 0.5) * o.resolution);
      const Eigen::Vector2d q = toRoom.transformPoint(centre);
      double d = 1e9;
      if (std::abs(q.y()) <= hy) d = std::min({d, std::abs(q.x() - hx), std::abs(q.x() + hx)});
      if (std::abs(q.x()) <= hx) d = std::min({d, std::abs(q.y() - hy), std::abs(q.y() + hy)});
      const double sigma = o.resolution;
      const double l = 4.0 * std::exp(-d * d / (2.0 * sigma * sigma));
      if (l > 1e-3) room.grid.addLogOdds(col, row, static_cast<float>(l));
    }
  }
  const Pose2 sensorInRoom = toRoom * pose;
  for (int i = 0; i < 720; ++i) {
    const double a = sensorInRoom.theta + i * M_PI / 360.0;
    const double dx = std::cos(a), dy = std::sin(a);
    double t = 1e9;
    if (dx > 1e-9) t = std::min(t, (hx - sensorInRoom.x) / dx);
    if (dx < -1e-9) t = std::min(t, (-hx - sensorInRoom.x) / dx);
    if (dy > 1e-9) t = std::min(t, (hy - sensorInRoom.y) / dy);
    if (dy < -1e-9) t = std::min(t, (-hy - sensorInRoom.y) / dy);
    const Eigen::Vector2d inRoom(sensorInRoom.x + t * dx, sensorInRoom.y + t * dy);
    const Eigen::Vector2d world = roomFrame.transformPoint(inRoom);
    room.scan.emplace_back(pose.inverse().transformPoint(world).cast<float>());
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
  void smoothedKernelEqualsADirectSum() {
    // 360 endpoints: the byte lanes are flushed every 127 (cells up to 2).
    const Pose2 truth{0.1, 0.05, -0.4};
    Room room = makeRoom(truth);
    CorrelationOptions o;
    o.score = CorrelationScore::SmoothedBinary;
    CorrelationMatcher m(o);
    CorrelationWorkspace work;
    std::vector<double> window;
    const Pose2 guess{0.13, 0.02, -0.39};
    m.scoreWindow(room.grid, room.scan, guess, work, window);
    const OccupancyGrid& g = room.grid;
    const int k = 4;
    double peak = 0.0;
    for (int dy = -k; dy <= k; ++dy) {
      for (int dx = -k; dx <= k; ++dx) {
        int direct = 0;
        for (const auto& b : room.scan) {
          const Eigen::Vector2d w = guess.transformPoint(b.cast<double>());
          const auto c = g.cellOf(w.x(), w.y());
          if (!g.contains(c.x() + dx, c.y() + dy)) continue;
          int v = 0;  // 2 occupied, 1 next to an occupied cell
          for (int r = -1; r <= 1; ++r) {
            for (int q = -1; q <= 1; ++q) {
              const int cc = c.x() + dx + q, rr = c.y() + dy + r;
              if (g.contains(cc, rr) && g.state(cc, rr) == CellState::Occupied) v = 1;
            }
          }
          if (g.state(c.x() + dx, c.y() + dy) == CellState::Occupied) v = 2;
          direct += v;
        }
        QCOMPARE(window[(dy + k) * 9 + dx + k], double(direct));
        peak = std::max(peak, double(direct));
      }
    }
    QVERIFY(peak > room.scan.size());  // most endpoints on or next to a wall
    // The match undoes the guess's offset as the binary score does.
    const Pose2 off{truth.x - 0.15, truth.y - 0.10, truth.theta - 2 * o.yawStep};
    const MatchResult r = m.match(room.grid, room.scan, off, work);
    QCOMPARE(r.dx, 3);
    QCOMPARE(r.dy, 2);
    QCOMPARE(r.yawIndex, 4);
    QVERIFY(r.score >= 1.8 * room.scan.size());  // nearly every endpoint on a wall (2 each)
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
  void subCellRefinementRecoversAFractionalShift() {
    const Pose2 truth{0.2, -0.1, 0.05};
    Room room = makeSmoothTiltedRoom(truth);
    CorrelationOptions o;
    o.score = CorrelationScore::LogOdds;
    o.yawOffsets = 1;
    // The guess is off by (−2.3, +1.4) cells: whole-cell matching can undo only (2, −1).
    const double res = 0.05;
    const Pose2 guess{truth.x - 2.3 * res, truth.y + 1.4 * res, truth.theta};
    CorrelationWorkspace work;
    const MatchResult plain = CorrelationMatcher(o).match(room.grid, room.scan, guess, work);
    QCOMPARE(plain.dx, 2);
    QCOMPARE(plain.dy, -1);
    o.subCellRefine = true;
    const MatchResult fine = CorrelationMatcher(o).match(room.grid, room.scan, guess, work);
    QCOMPARE(fine.dx, plain.dx);  // the lattice optimum is unchanged
    QCOMPARE(fine.dy, plain.dy);
    QCOMPARE(fine.score, plain.score);
    const double plainError = std::hypot(plain.pose.x - truth.x, plain.pose.y - truth.y);
    const double fineError = std::hypot(fine.pose.x - truth.x, fine.pose.y - truth.y);
    qInfo("whole-cell error %.4f m, refined %.4f m", plainError, fineError);
    QVERIFY(plainError > 0.4 * res);  // (0.3, 0.4) cells left over
    QVERIFY(fineError < 0.12 * res);  // the parabola finds the peak within ~0.1 cell
  }
  void subCellRefinementRefinesYaw() {
    const Pose2 truth{-0.1, 0.15, -0.2};
    Room room = makeSmoothTiltedRoom(truth);
    CorrelationOptions o;
    o.score = CorrelationScore::LogOdds;
    o.yawOffsets = 5;
    o.yawStep = 0.01;  // rad
    // 1.4 yaw steps off: the lattice undoes 1 step, the fit most of the remaining 0.4.
    const Pose2 guess{truth.x, truth.y, truth.theta - 0.014};
    CorrelationWorkspace work;
    const MatchResult plain = CorrelationMatcher(o).match(room.grid, room.scan, guess, work);
    o.subCellRefine = true;
    const MatchResult fine = CorrelationMatcher(o).match(room.grid, room.scan, guess, work);
    QCOMPARE(fine.yawIndex, plain.yawIndex);
    const double plainError = std::abs(plain.pose.theta - truth.theta);
    const double fineError = std::abs(fine.pose.theta - truth.theta);
    qInfo("whole-step yaw error %.5f rad, refined %.5f rad", plainError, fineError);
    QVERIFY(plainError > 0.003);
    QVERIFY(fineError < 0.5 * plainError);
  }
  void refinementOffIsTheWholeCellMatch() {
    // The default (off) keeps the best lattice pose exactly (whole cells and yaw steps).
    const Pose2 truth{0.3125, -0.2125, 0.2};
    Room room = makeRoom(truth);
    CorrelationOptions o;
    QVERIFY(!o.subCellRefine);
    CorrelationWorkspace work;
    const Pose2 guess{truth.x - 0.15, truth.y - 0.10, truth.theta};
    const MatchResult r = CorrelationMatcher(o).match(room.grid, room.scan, guess, work);
    QCOMPARE(r.pose.x, guess.x + r.dx * 0.05);
    QCOMPARE(r.pose.y, guess.y + r.dy * 0.05);
  }
};

QTEST_GUILESS_MAIN(TestCorrelation)
#include "test_correlation.moc"
