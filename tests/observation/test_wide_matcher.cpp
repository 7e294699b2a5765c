// The branch-and-bound wide-window scan matcher (observation/branch_bound_matcher.h):
// it returns the exact lattice maximum (the same score as scoring every lattice pose at
// full resolution), its pyramid bounds every block it stands for, and in a mapped room it
// finds a pose 0.8 m and 23° away from the guess, where the local correlative search and
// Gauss–Newton (scan_refiner.h) stay in a wrong local optimum.
#include <QtTest>

#include <cmath>
#include <random>

#include "observation/branch_bound_matcher.h"
#include "observation/correlation_matcher.h"
#include "observation/likelihood_field.h"
#include "observation/scan_refiner.h"
#include "slam/rbpf_synthetic_world.h"

using namespace pfslam;

namespace {

double angleError(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * M_PI));
}

// A random raster of scores in [0, 1] with a few exact ties (0 and 1 values).
ScoreRaster randomRaster(int cx0, int cy0, int w, int h, std::mt19937& rng) {
  ScoreRaster r;
  r.cx0 = cx0, r.cy0 = cy0, r.width = w, r.height = h;
  std::uniform_real_distribution<float> u(0.0F, 1.0F);
  r.values.resize(static_cast<std::size_t>(w) * h);
  for (float& v : r.values) {
    const float x = u(rng);
    v = x < 0.3F ? 0.0F : x;
  }
  return r;
}

// The best lattice score among poses more than `radius` cells (per axis) from the
// translation (ex, ey), scored at full resolution.
float bruteForceRunnerUp(const ScoreRaster& r, const WideMatchLattice& l, int ex, int ey,
                         int radius) {
  float best = 0.0F;
  for (const auto& cells : l.cells) {
    for (int dy = -l.window; dy <= l.window; ++dy) {
      for (int dx = -l.window; dx <= l.window; ++dx) {
        if (std::abs(dx - ex) <= radius && std::abs(dy - ey) <= radius) continue;
        float sum = 0.0F;
        for (const Eigen::Vector2i& c : cells) sum += r.at(c.x() + dx, c.y() + dy);
        best = std::max(best, sum);
      }
    }
  }
  return best;
}

}  // namespace

class TestWideMatcher : public QObject {
  Q_OBJECT
 private slots:
  void pyramidBoundsItsBlocks() {
    std::mt19937 rng(7);
    const ScoreRaster base = randomRaster(-5, 3, 23, 17, rng);
    const MaxPyramid pyramid(base, 4);
    for (int h = 1; h < 4; ++h) {
      for (int cy = 3; cy < 20; ++cy) {
        for (int cx = -5; cx < 18; ++cx) {
          float m = 0.0F;
          for (int y = cy; y < cy + (1 << h); ++y)
            for (int x = cx; x < cx + (1 << h); ++x) m = std::max(m, base.at(x, y));
          QCOMPARE(pyramid.level(h).at(cx, cy), m);
        }
      }
    }
  }
  void equalsBruteForceOnSmallCases() {
    for (unsigned seed = 1; seed <= 20; ++seed) {
      std::mt19937 rng(seed);
      std::uniform_real_distribution<float> u(-1.5F, 1.5F);
      std::vector<Eigen::Vector2f> body(25);
      for (auto& p : body) p = {u(rng), u(rng)};
      const Pose2 guess{0.3, -0.2, 0.4};
      WideMatchOptions o;
      o.linearWindow = 0.3;  // ±6 cells
      o.angularWindow = 0.1;
      o.angularStep = 0.02;  // 11 yaws
      const WideMatchLattice lattice = wideMatchLattice(body, guess, 0.05, o);
      int cx0, cy0, w, h;
      wideMatchRegion(lattice, cx0, cy0, w, h);
      const ScoreRaster raster = randomRaster(cx0, cy0, w, h, rng);
      const MaxPyramid pyramid(raster, wideMatchLevels(lattice));
      const WideMatchResult bb = branchAndBoundMatch(pyramid, lattice, guess);
      const WideMatchResult bf = bruteForceMatch(raster, lattice, guess);
      QCOMPARE(lattice.yaws.size(), std::size_t{11});
      QCOMPARE(bb.score, bf.score);
      // Random scores: the maximum is unique, so the poses agree too.
      QCOMPARE(bb.pose.x, bf.pose.x);
      QCOMPARE(bb.pose.y, bf.pose.y);
      QCOMPARE(bb.pose.theta, bf.pose.theta);
    }
  }
  void runnerUpEqualsBruteForceOutsideTheExcludedSquare() {
    // runnerUpMatch(): the exact maximum over the lattice poses outside the square of
    // ±⌊distance / r⌋ cells around the best one, at every yaw.
    for (unsigned seed = 1; seed <= 20; ++seed) {
      std::mt19937 rng(seed);
      std::uniform_real_distribution<float> u(-1.5F, 1.5F);
      std::vector<Eigen::Vector2f> body(25);
      for (auto& p : body) p = {u(rng), u(rng)};
      const Pose2 guess{0.3, -0.2, 0.4};
      WideMatchOptions o;
      o.linearWindow = 0.5;  // ±10 cells
      o.angularWindow = 0.06;
      o.angularStep = 0.02;
      const WideMatchLattice lattice = wideMatchLattice(body, guess, 0.05, o);
      int cx0, cy0, w, h;
      wideMatchRegion(lattice, cx0, cy0, w, h);
      const ScoreRaster raster = randomRaster(cx0, cy0, w, h, rng);
      const MaxPyramid pyramid(raster, wideMatchLevels(lattice));
      const WideMatchResult best = branchAndBoundMatch(pyramid, lattice, guess);
      const double distance = 0.1 + 0.02 * seed;  // 3 to 9 cells
      const WideMatchResult second = runnerUpMatch(pyramid, lattice, guess, best.pose, distance);
      const int ex = static_cast<int>(std::lround((best.pose.x - guess.x) / 0.05));
      const int ey = static_cast<int>(std::lround((best.pose.y - guess.y) / 0.05));
      const int radius = static_cast<int>(std::floor(distance / 0.05 + 1e-9));
      QCOMPARE(static_cast<float>(second.score),
               bruteForceRunnerUp(raster, lattice, ex, ey, radius));
      QVERIFY(second.score < best.score);
      QVERIFY(std::abs(second.pose.x - best.pose.x) > radius * 0.05 - 1e-9 ||
              std::abs(second.pose.y - best.pose.y) > radius * 0.05 - 1e-9);
    }
  }
  void equalsBruteForceOnAMappedRoom() {
    const auto world = test::room();
    const TiledGrid map = test::mapOf(world, {{0.0, 0.0, 0.0}, {-1.5, 1.0, 2.0}});
    const Pose2 truth{0.4, 0.3, 0.2};
    const auto scan = test::castScan(world, truth, 181);
    WideMatchOptions o;
    o.linearWindow = 0.4;
    o.angularWindow = 0.06;
    const Pose2 guess{truth.x + 0.2, truth.y - 0.15, truth.theta + 0.04};
    const WideMatchLattice lattice = wideMatchLattice(scan, guess, map.resolution(), o);
    int cx0, cy0, w, h;
    wideMatchRegion(lattice, cx0, cy0, w, h);
    const ScoreRaster raster = likelihoodScores(map, 0.05, cx0, cy0, w, h);
    const WideMatchResult bb = wideMatch(map, 0.05, scan, guess, o);
    const WideMatchResult bf = bruteForceMatch(raster, lattice, guess);
    QCOMPARE(bb.score, bf.score);
    QVERIFY(bf.meanScore > 0.8);
    // A map prunes: far fewer bounds and leaves scored than lattice poses.
    QVERIFY(bb.nodesScored * 4 < bf.nodesScored);
  }
  void findsTheTruePoseWhereTheLocalMatcherCannot() {
    const auto world = test::room();
    // The rbpf presets' map: likelihood field truncated at 0.15 m.
    TiledGridParams params;
    params.maxDistance = 0.15;
    const TiledGrid map =
        test::mapOf(world, {{0.0, 0.0, 0.0}, {-1.5, 1.0, 2.0}, {2.0, 1.5, -1.0}}, params);
    const LikelihoodField field(map, 0.05);
    const Pose2 truth{0.4, 0.3, 0.2};
    const auto scan = test::castScan(world, truth);
    // Odometry 0.9 m and 26° off (a fast turn with wheel slip).
    const Pose2 guess{truth.x + 0.7, truth.y - 0.55, truth.theta + 0.45};
    const RefinedMatch local = refineScan(field, scan, guess, ScanRefinerOptions{});
    const WideMatchOptions o;  // ±1 m × ±30° at full resolution
    QVERIFY(o.linearWindow >= 1.0 && o.angularWindow >= 0.5235);
    const WideMatchResult wide = wideMatch(map, 0.05, scan, guess, o);
    const RefinedMatch refined = refineScan(field, scan, wide.pose, ScanRefinerOptions{});
    qInfo(
        "local error %.3f m %.3f rad (matched %.2f); wide %.3f m %.4f rad (mean score %.2f, "
        "%ld nodes); refined %.4f m",
        std::hypot(local.pose.x - truth.x, local.pose.y - truth.y),
        angleError(local.pose.theta, truth.theta), local.matchedFraction,
        std::hypot(wide.pose.x - truth.x, wide.pose.y - truth.y),
        angleError(wide.pose.theta, truth.theta), wide.meanScore, wide.nodesScored,
        std::hypot(refined.pose.x - truth.x, refined.pose.y - truth.y));
    QVERIFY(std::hypot(local.pose.x - truth.x, local.pose.y - truth.y) > 0.3);
    QVERIFY(std::hypot(wide.pose.x - truth.x, wide.pose.y - truth.y) < 0.075);
    QVERIFY(angleError(wide.pose.theta, truth.theta) < 0.01);
    QVERIFY(wide.meanScore > 0.7);
    QVERIFY(std::hypot(refined.pose.x - truth.x, refined.pose.y - truth.y) < 0.015);
    QVERIFY(angleError(refined.pose.theta, truth.theta) < 0.005);
  }
  void oldMapScoresMaskTheRecentMap() {
    // oldMapScores(): likelihood scores where the tile's stamp is below `before`, 0 in
    // tiles stamped since and in tiles never stamped.
    const test::RevisitScene s = test::revisitScene({0.6, -0.2, 0.03});
    const int cx0 = -220, cy0 = -40, w = 440, h = 80;
    const ScoreRaster all = likelihoodScores(s.map, 0.05, cx0, cy0, w, h);
    const ScoreRaster old = oldMapScores(s.map, 0.05, s.before, cx0, cy0, w, h);
    int oldCells = 0, maskedCells = 0;
    for (int cy = cy0; cy < cy0 + h; ++cy) {
      for (int cx = cx0; cx < cx0 + w; ++cx) {
        const bool isOld = s.map.stampOfCell(cx, cy) < s.before;
        QCOMPARE(old.at(cx, cy), isOld ? all.at(cx, cy) : 0.0F);
        if (all.at(cx, cy) > 0.5F) ++(isOld ? oldCells : maskedCells);
      }
    }
    QVERIFY(oldCells > 200 && maskedCells > 200);  // both maps are there, one is masked
    QCOMPARE(meanScoreAt(old, s.scan, s.truth, 1) > meanScoreAt(old, s.scan, s.drifted, 1), true);
  }
  void oldMapMatchClosesTheLoopWhereTheWholeMapCannot() {
    // Back at the start after drifting 0.6 m along the corridor and 2°: near the drifted pose the
    // map written since explains the scan better than the old map at the true pose, so the local
    // match and the wide search over the whole map stay drifted; scored on the old map alone, the
    // wide search finds the true pose.
    TiledGridParams params;
    params.maxDistance = 0.15;  // the rbpf presets' field
    const test::RevisitScene s = test::revisitScene({0.6, -0.2, 0.03}, params);
    const LikelihoodField field(s.map, 0.05);
    const RefinedMatch local = refineScan(field, s.scan, s.drifted, ScanRefinerOptions{});
    const WideMatchOptions o;  // ±1 m × ±30°
    const WideMatchResult whole = wideMatch(s.map, 0.05, s.scan, s.drifted, o);
    const OldMapMatch old = oldMapMatch(s.map, 0.05, s.scan, s.drifted, local.pose, o, s.before);
    const auto error = [&](const Pose2& p) { return std::hypot(p.x - s.truth.x, p.y - s.truth.y); };
    qInfo(
        "drift %.3f m; local %.3f m (matched %.2f); whole map %.3f m (mean %.2f); old map "
        "%.3f m %.4f rad (old-map mean %.2f, local's %.2f)",
        error(s.drifted), error(local.pose), local.matchedFraction, error(whole.pose),
        whole.meanScore, error(old.candidate.pose),
        angleError(old.candidate.pose.theta, s.truth.theta), old.candidate.meanScore,
        old.localMeanScore);
    QVERIFY(error(s.drifted) > 0.4);
    QVERIFY(error(local.pose) > 0.4);
    QVERIFY(error(whole.pose) > 0.2);
    QVERIFY(error(old.candidate.pose) < 0.075);
    QVERIFY(angleError(old.candidate.pose.theta, s.truth.theta) < 0.01);
    QVERIFY(old.candidate.meanScore - old.localMeanScore > 0.2);
    // The pillars make the place unique: nothing 0.5 m or farther away comes close.
    QVERIFY(old.candidate.meanScore - old.runnerUpMeanScore > 0.2);
    QVERIFY(old.closes(0.1));
  }
  void oldMapMatchDoesNotCloseInAFeaturelessCorridor() {
    // The same revisit in a corridor without pillars: on the old map the candidate corrects
    // the drift across the corridor (it beats the local match by far), but it can slide
    // along the corridor's axis, where a pose 0.5 m or more away explains the endpoints as
    // well. The margin over the local match alone would close the loop at an arbitrary
    // place along the axis (MIT CSAIL seed 4: a 2.4 m closure with the runner-up 0.02
    // below the candidate); the test of uniqueness refuses it.
    TiledGridParams params;
    params.maxDistance = 0.15;
    const test::RevisitScene s =
        test::revisitScene({0.6, -0.2, 0.03}, params, test::corridor(60.0, 1.0));
    const LikelihoodField field(s.map, 0.05);
    const RefinedMatch local = refineScan(field, s.scan, s.drifted, ScanRefinerOptions{});
    const OldMapMatch old =
        oldMapMatch(s.map, 0.05, s.scan, s.drifted, local.pose, WideMatchOptions{}, s.before);
    qInfo("corridor: %zu old endpoints, candidate %.3f, runner-up %.3f, local %.3f",
          old.endpoints.size(), old.candidate.meanScore, old.runnerUpMeanScore, old.localMeanScore);
    QVERIFY(old.endpoints.size() >= OldMapMatch::kMinEndpoints);
    QVERIFY(old.candidate.meanScore - old.localMeanScore > 0.1);
    QVERIFY(old.candidate.meanScore - old.runnerUpMeanScore < 0.05);
    QVERIFY(!old.closes(0.1));
  }
  void oldMapMatchOnThePfMap() {
    // The revisit scene of the rbpf test on the pf engine's map and stamps (blocks of
    // RevisitStamps, the same 1.6 m as a tile): old map east, drifted recent map west.
    const auto world = test::pillaredCorridor();
    const Pose2 drift{0.6, -0.2, 0.03}, truth{1.5, 0.1, 0.05};
    OccupancyGrid grid;
    RevisitStamps stamps;
    const auto add = [&](const Pose2& p, const Pose2& at, double range, double stamp) {
      PreparedScan scan;
      scan.hits = test::castScan(world, p, 361, 2 * M_PI, range);
      grid.integrate(scan, at);
      stamps.stamp(scan.hits, at, stamp, 2.5);
    };
    for (const Pose2& p : {Pose2{4.0, 0.0, 0.0}, Pose2{6.0, 0.1, 0.0}, Pose2{8.0, 0.0, 0.0}})
      add(p, p, 3.5, 0.0);
    for (const Pose2& p : {Pose2{-7.0, 0.0, 3.1}, Pose2{-5.0, 0.1, 3.0}, Pose2{-3.0, 0.0, 3.1},
                           Pose2{-1.0, -0.1, 0.0}, Pose2{0.5, 0.0, 0.0}})
      add(p, drift * p, 3.0, 100.0);
    const Pose2 drifted = drift * truth;
    const auto scan = test::castScan(world, truth, 361, 2 * M_PI, 9.5);
    const WideMatchResult whole = wideMatch(grid, scan, drifted, WideMatchOptions{});
    const OldMapMatch old =
        oldMapMatch(grid, stamps, scan, drifted, drifted, WideMatchOptions{}, 50.0);
    const auto error = [&](const Pose2& p) { return std::hypot(p.x - truth.x, p.y - truth.y); };
    qInfo(
        "pf map: whole map %.3f m (mean %.2f); old map %.3f m %.4f rad (%zu endpoints, mean "
        "%.2f, local's %.2f)",
        error(whole.pose), whole.meanScore, error(old.candidate.pose),
        angleError(old.candidate.pose.theta, truth.theta), old.endpoints.size(),
        old.candidate.meanScore, old.localMeanScore);
    QVERIFY(error(whole.pose) > 0.2);
    QVERIFY(error(old.candidate.pose) < 0.075);
    QVERIFY(angleError(old.candidate.pose.theta, truth.theta) < 0.01);
    QVERIFY(old.candidate.meanScore - old.localMeanScore > 0.2);
    QVERIFY(old.closes(0.1));
  }
  void findsThePoseOnThePfMap() {
    // The pf engine's dense occupancy grid (smoothed raster scores): the pf engine's 9×9-cell,
    // ±1° correlation window cannot reach a pose 0.9 m and 26° off; the wide search does.
    const auto world = test::room();
    OccupancyGrid grid;
    for (const Pose2& p : {Pose2{0.0, 0.0, 0.0}, Pose2{-1.5, 1.0, 2.0}, Pose2{2.0, 1.5, -1.0}}) {
      PreparedScan scan;
      scan.hits = test::castScan(world, p);
      grid.integrate(scan, p);
    }
    const Pose2 truth{0.4, 0.3, 0.2};
    const auto scan = test::castScan(world, truth);
    const Pose2 guess{truth.x + 0.7, truth.y - 0.55, truth.theta + 0.45};
    CorrelationWorkspace work;
    const MatchResult local =
        CorrelationMatcher(CorrelationOptions{}).match(grid, scan, guess, work);
    const WideMatchResult wide = wideMatch(grid, scan, guess, WideMatchOptions{});
    qInfo(
        "pf map: local error %.3f m, wide %.3f m %.4f rad (mean score %.2f); near occupied "
        "%.2f at the guess, %.2f at the wide pose",
        std::hypot(local.pose.x - truth.x, local.pose.y - truth.y),
        std::hypot(wide.pose.x - truth.x, wide.pose.y - truth.y),
        angleError(wide.pose.theta, truth.theta), wide.meanScore,
        nearOccupiedFraction(grid, scan, guess), nearOccupiedFraction(grid, scan, wide.pose));
    QVERIFY(std::hypot(local.pose.x - truth.x, local.pose.y - truth.y) > 0.5);
    QVERIFY(std::hypot(wide.pose.x - truth.x, wide.pose.y - truth.y) < 0.075);
    QVERIFY(angleError(wide.pose.theta, truth.theta) < 0.01);
    QVERIFY(nearOccupiedFraction(grid, scan, guess) < 0.3);
    QVERIFY(nearOccupiedFraction(grid, scan, wide.pose) > 0.9);
  }
};

QTEST_GUILESS_MAIN(TestWideMatcher)
#include "test_wide_matcher.moc"
