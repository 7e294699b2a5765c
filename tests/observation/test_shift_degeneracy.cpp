// Degeneracy awareness of the correlation's shift (observation/shift_degeneracy.h): the
// fitted Hessian is exact on a quadratic, only the flat direction's shift is dropped, and
// in a corridor mapped up to a frontier the match no longer drags the particle back
// along the axis while still correcting it across; pf's wide-window recovery there
// keeps its predicted position along the axis too (withoutDegenerateMove).
#include <QtTest>

#include <cmath>

#include "observation/branch_bound_matcher.h"
#include "observation/correlation_matcher.h"
#include "observation/shift_degeneracy.h"

using namespace pfslam;

namespace {

// A corridor along x: walls one cell thick through cell centres at y = ±1.025 m, mapped
// from x = −20 m up to the frontier x = 2 m (earlier scans saw no further). The scan is
// what a 721-beam, 180° LiDAR at the origin sees of the whole (unbounded) corridor up to
// 20 m: its endpoints beyond the frontier fall on unknown cells.
struct Corridor {
  OccupancyGrid grid;
  std::vector<Eigen::Vector2f> scan;
};

Corridor makeCorridor() {
  MappingOptions o;
  o.resolution = 0.05;
  o.initialSize = 50.0;
  Corridor c{OccupancyGrid(o), {}};
  const double wallY = 1.025;
  for (double x = -20.0; x <= 2.0; x += 0.025) {
    for (double y : {-wallY, wallY}) {
      const auto cell = c.grid.cellOf(x, y);
      if (c.grid.state(cell.x(), cell.y()) != CellState::Occupied)
        c.grid.addLogOdds(cell.x(), cell.y(), 2.0F);
    }
  }
  for (int i = 0; i <= 720; ++i) {
    const double a = -M_PI / 2 + i * M_PI / 720.0;
    if (std::abs(std::sin(a)) < 1e-9) continue;
    const double t = wallY / std::abs(std::sin(a));
    if (t > 20.0) continue;
    c.scan.emplace_back(static_cast<float>(t * std::cos(a)), static_cast<float>(t * std::sin(a)));
  }
  return c;
}

CorrelationOptions corridorOptions(double degeneracyRatio) {
  CorrelationOptions o;
  o.windowHalfCells = 4;
  o.yawOffsets = 5;
  o.yawStep = 0.0087266462599716477;  // 0.5°
  o.score = CorrelationScore::SmoothedBinary;
  o.shiftPenalty = 0.5;
  o.subCellRefine = true;
  o.degeneracyRatio = degeneracyRatio;
  return o;
}

}  // namespace

class TestShiftDegeneracy : public QObject {
  Q_OBJECT

 private slots:
  void hessianOfAQuadraticIsExact() {
    const int k = 3, side = 2 * k + 1;
    std::vector<double> s(side * side);
    for (int dy = -k; dy <= k; ++dy)
      for (int dx = -k; dx <= k; ++dx)
        s[(dy + k) * side + dx + k] = 3.0 + dx - 2.0 * dx * dx - 0.5 * dx * dy - 5.0 * dy * dy;
    const Eigen::Matrix2d h = scoreHessian(s.data(), k);
    QVERIFY(std::abs(h(0, 0) + 4.0) < 1e-9);
    QVERIFY(std::abs(h(0, 1) + 0.5) < 1e-9);
    QVERIFY(std::abs(h(1, 0) + 0.5) < 1e-9);
    QVERIFY(std::abs(h(1, 1) + 10.0) < 1e-9);
  }

  void onlyTheFlatDirectionsShiftIsDropped() {
    Eigen::Matrix2d corridor;  // curved across (y), almost flat along (x)
    corridor << -0.1, 0.0, 0.0, -10.0;
    const Eigen::Vector2d shift(2.0, 0.5);
    const Eigen::Vector2d kept = constrainedShift(corridor, shift, 0.3);
    QVERIFY(std::abs(kept.x()) < 1e-12);
    QVERIFY(std::abs(kept.y() - 0.5) < 1e-12);
    // The same corridor turned by 30°: the shift along its axis goes, across it stays.
    const double a = M_PI / 6;
    Eigen::Matrix2d r;
    r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    const Eigen::Vector2d turned = constrainedShift(r * corridor * r.transpose(), r * shift, 0.3);
    QVERIFY((turned - r * Eigen::Vector2d(0.0, 0.5)).norm() < 1e-12);
    // Curvature ratio 0.5 ≥ 0.3, ratio 0, and no peak at all: the shift is unchanged.
    Eigen::Matrix2d room;
    room << -5.0, 0.0, 0.0, -10.0;
    QCOMPARE(constrainedShift(room, shift, 0.3), shift);
    QCOMPARE(constrainedShift(corridor, shift, 0.0), shift);
    QCOMPARE(constrainedShift(Eigen::Matrix2d::Zero(), shift, 0.3), shift);
  }

  void corridorMatchKeepsThePredictedPositionAlongTheAxis() {
    const Corridor c = makeCorridor();
    CorrelationWorkspace work;
    // 2 cells off across the corridor and 0.5° off in heading, right along it.
    const Pose2 predicted{0.0, 0.1, 0.0087266462599716477};
    const MatchResult plain =
        CorrelationMatcher(corridorOptions(0.0)).match(c.grid, c.scan, predicted, work);
    // Without it the frontier drags the particle back: shifted back, the far endpoints
    // land on the mapped wall.
    QVERIFY2(plain.pose.x < -0.1, qPrintable(QString::number(plain.pose.x)));
    const MatchResult aware =
        CorrelationMatcher(corridorOptions(0.3)).match(c.grid, c.scan, predicted, work);
    QVERIFY2(std::abs(aware.pose.x - predicted.x) < 0.01,
             qPrintable(QString::number(aware.pose.x)));
    // Across the corridor the walls still pull it onto the truth (y = 0).
    QVERIFY2(std::abs(aware.pose.y) < 0.025, qPrintable(QString::number(aware.pose.y)));
    // The heading moves towards the truth (0) too, though less surely than y: the walls
    // near enough to be mapped move by under a cell for a 0.5° turn.
    QVERIFY2(std::abs(aware.pose.theta) < 0.75 * predicted.theta,
             qPrintable(QString::number(aware.pose.theta)));
  }

  // The wide search slides back along the corridor (the frontier drag over ±1 m); the
  // local match at its pose reports the axis as degenerate, and the move is kept only
  // across it: the recovered pose keeps the predicted x, and the wide y and heading.
  void wideMoveAlongTheDegenerateAxisIsDropped() {
    const Corridor c = makeCorridor();
    CorrelationWorkspace work;
    const Pose2 predicted{0.0, 0.1, 0.0087266462599716477};
    const WideMatchResult wide = wideMatch(c.grid, c.scan, predicted, WideMatchOptions{});
    QVERIFY2(wide.pose.x < -0.2, qPrintable(QString::number(wide.pose.x)));
    const CorrelationMatcher matcher(corridorOptions(0.3));
    const MatchResult there = matcher.match(c.grid, c.scan, wide.pose, work);
    QVERIFY(there.degenerate.has_value());
    QVERIFY2(std::abs(there.degenerate->x()) > 0.99,
             qPrintable(QString::number(there.degenerate->x())));
    const Pose2 kept = withoutDegenerateMove(predicted, wide.pose, there.degenerate);
    QVERIFY2(std::abs(kept.x - predicted.x) < 0.01 * std::abs(wide.pose.x),
             qPrintable(QString::number(kept.x)));
    QVERIFY(std::abs(kept.y - wide.pose.y) < 0.01 * std::abs(wide.pose.y - predicted.y) + 1e-3);
    QCOMPARE(kept.theta, wide.pose.theta);
    // Without a degenerate direction (degeneracyRatio 0) the wide pose is taken whole.
    const MatchResult plain =
        CorrelationMatcher(corridorOptions(0.0)).match(c.grid, c.scan, wide.pose, work);
    QVERIFY(!plain.degenerate.has_value());
    QCOMPARE(withoutDegenerateMove(predicted, wide.pose, plain.degenerate), wide.pose);
  }
};

QTEST_GUILESS_MAIN(TestShiftDegeneracy)
#include "test_shift_degeneracy.moc"
