// Scan refinement and the improved proposal (Grisetti et al., T-RO 2007) on synthetic
// worlds with known poses: in a room the match recovers an offset guess to sub-cell
// accuracy; in a corridor the cross-corridor offset is recovered while the fitted
// Gaussian stays widest along the corridor, where the scan says nothing; with an empty
// map the proposal falls back to odometry.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "filter/random_stream.h"
#include "observation/likelihood_field.h"
#include "observation/scan_refiner.h"
#include "rbpf_synthetic_world.h"
#include "slam/rbpf_proposal.h"

using namespace pfslam;

namespace {

double angleError(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * M_PI));
}

}  // namespace

class TestRbpfProposal : public QObject {
  Q_OBJECT
 private slots:
  void fieldInterpolatesDistance() {
    const auto world = test::room();
    const TiledGrid map = test::mapOf(world, {{0.0, 0.0, 0.0}, {-1.0, 1.0, 1.0}});
    const LikelihoodField field(map, 0.05);
    // 0.1 m inside the bottom wall (y = −3), far from other walls: d ≈ 0.1 m (cell
    // centres quantise the wall to ±½ cell), gradient pointing away from the wall.
    Eigen::Vector2d g;
    const double d = field.distance(-2.0, -2.9, g);
    QVERIFY2(std::abs(d - 0.1) < 0.03, qPrintable(QString::number(d)));
    QVERIFY(g.y() > 0.5);
    QCOMPARE(field.distance(-2.0, 0.0), field.maxDistance());
  }
  void latticeLikelihoodsEqualThosePosePerPose() {
    // The batched lattice evaluation gives logLikelihood()'s values bit for bit, for
    // lattices narrower and wider than a cell, with a stride, and with endpoints outside
    // the map (no tile) and across tile boundaries.
    const auto world = test::room();
    const TiledGrid map = test::mapOf(world, {{0.0, 0.0, 0.0}, {-1.5, 1.0, 2.0}});
    const LikelihoodField field(map, 0.05);
    auto scan = test::castScan(world, {0.31, -0.22, 0.4});
    scan.emplace_back(30.0F, -2.0F);
    scan.emplace_back(-0.8F, 25.0F);
    struct Lattice {
      int k;
      double stepXY, stepTheta;
      int stride;
    };
    for (const Lattice& t : {Lattice{1, 0.01, 0.005, 1}, Lattice{2, 0.03, 0.01, 3},
                             Lattice{0, 0.01, 0.005, 1}, Lattice{1, 0.07, 0.02, 2}}) {
      const Pose2 centre{0.3 + 0.017 * t.k, -0.2, 0.41};
      std::vector<double> lattice;
      field.latticeLogLikelihoods(scan, centre, t.k, t.stepXY, t.stepTheta, t.stride, lattice);
      const int n = 2 * t.k + 1;
      QCOMPARE(lattice.size(), static_cast<std::size_t>(n * n * n));
      std::size_t index = 0;
      for (int i = -t.k; i <= t.k; ++i) {
        for (int j = -t.k; j <= t.k; ++j) {
          for (int l = -t.k; l <= t.k; ++l, ++index) {
            const Pose2 x{centre.x + i * t.stepXY, centre.y + j * t.stepXY,
                          centre.theta + l * t.stepTheta};
            const double single = field.logLikelihood(scan, x, t.stride);
            QVERIFY2(lattice[index] == single,  // exact, not QCOMPARE's fuzzy compare
                     qPrintable(QString("%1 vs %2").arg(lattice[index], 0, 'g', 17).arg(single)));
          }
        }
      }
    }
  }
  void roomMatchRecoversTheOffset() {
    const auto world = test::room();
    const Pose2 truth{0.4, 0.3, 0.2};
    const TiledGrid map = test::mapOf(world, {{0.0, 0.0, 0.0}, {-1.5, 1.0, 2.0}, {2.0, 1.5, -1.0}});
    const LikelihoodField field(map, 0.05);
    const auto scan = test::castScan(world, truth);
    ScanRefinerOptions o;
    const Pose2 guess{truth.x + 0.09, truth.y - 0.07, truth.theta + 0.015};
    const RefinedMatch m = refineScan(field, scan, guess, o);
    qInfo("match error %.4f %.4f m %.4f rad, matched %.2f", m.pose.x - truth.x, m.pose.y - truth.y,
          m.pose.theta - truth.theta, m.matchedFraction);
    QVERIFY(m.ok);
    QVERIFY(m.matchedFraction > 0.9);
    // Sub-cell: the map quantises walls to 5 cm cells, the refinement averages that out.
    QVERIFY(std::abs(m.pose.x - truth.x) < 0.015);
    QVERIFY(std::abs(m.pose.y - truth.y) < 0.015);
    QVERIFY(angleError(m.pose.theta, truth.theta) < 0.005);
  }
  void proposalDrawsNearTheMatchAndWeighsByEta() {
    const auto world = test::room();
    const Pose2 previous{0.0, 0.0, 0.0}, truth{0.5, 0.1, 0.1};
    const TiledGrid map = test::mapOf(world, {previous, {-1.5, 1.0, 2.0}});
    const LikelihoodField field(map, 0.05);
    const auto scan = test::castScan(world, truth);
    RbpfOptions o;
    // Odometry says 0.56 m, 0.08 rad: off by 6 cm and 1.1°.
    const Pose2 increment{0.56, 0.12, 0.08};
    double meanX = 0, meanY = 0, meanT = 0;
    const int n = 50;
    double logEta = 0;
    for (int i = 0; i < n; ++i) {
      RandomStream random(1, 2, static_cast<std::uint64_t>(i));
      const ProposalResult r = improvedProposal(field, scan, previous, increment, o, random);
      QVERIFY(r.matched);
      meanX += r.pose.x / n, meanY += r.pose.y / n, meanT += r.pose.theta / n;
      logEta = r.logEta;
    }
    qInfo("proposal mean error %.4f %.4f m %.4f rad", meanX - truth.x, meanY - truth.y,
          meanT - truth.theta);
    QVERIFY(std::abs(meanX - truth.x) < 0.015);
    QVERIFY(std::abs(meanY - truth.y) < 0.015);
    QVERIFY(std::abs(meanT - truth.theta) < 0.005);
    // A worse map fit gives a smaller η: the same scan against a map of another room.
    const TiledGrid other = test::mapOf(test::room(7.0, 6.0), {previous});
    RandomStream random(1, 2, 0);
    const ProposalResult worse =
        improvedProposal(LikelihoodField(other, 0.05), scan, previous, increment, o, random);
    QVERIFY(worse.logEta < logEta);
  }
  void meanIsTheFittedGaussiansCentre() {
    // ProposalResult::mean (RbpfOptions::pathAtMean) is μ, the centre the pose is drawn
    // around: the same for every random stream, and the average of many draws.
    const auto world = test::room();
    const Pose2 previous{0.0, 0.0, 0.0};
    const TiledGrid map = test::mapOf(world, {previous, {-1.5, 1.0, 2.0}});
    const LikelihoodField field(map, 0.05);
    const auto scan = test::castScan(world, {0.5, 0.1, 0.1});
    const Pose2 increment{0.56, 0.12, 0.08};
    RbpfOptions o;
    RandomStream first(1, 2, 0);
    const Pose2 mu = improvedProposal(field, scan, previous, increment, o, first).mean;
    const int n = 400;
    double x = 0, y = 0, theta = 0, spread = 0;
    for (int i = 0; i < n; ++i) {
      RandomStream random(7, 3, static_cast<std::uint64_t>(i));
      const ProposalResult r = improvedProposal(field, scan, previous, increment, o, random);
      QVERIFY(r.mean == mu);  // bit for bit: the draw does not move the centre
      x += r.pose.x / n, y += r.pose.y / n, theta += r.pose.theta / n;
      spread += std::hypot(r.pose.x - mu.x, r.pose.y - mu.y) / n;
    }
    qInfo("mean of draws - mu: %.5f %.5f m %.5f rad; mean draw distance %.4f m", x - mu.x, y - mu.y,
          theta - mu.theta, spread);
    QVERIFY(spread > 0.001);  // the draws do scatter
    QVERIFY(std::abs(x - mu.x) < spread / 5);
    QVERIFY(std::abs(y - mu.y) < spread / 5);
    QVERIFY(angleError(theta, mu.theta) < 0.002);
  }
  void corridorIsUnconstrainedAlongItsAxis() {
    const auto world = test::corridor();
    // Mapped from every metre of the corridor, so that walls erased by grazing rays are
    // filled again by the hits of nearer scans.
    std::vector<Pose2> poses;
    for (double x = -12.0; x <= 8.0; x += 1.0) poses.push_back({x, 0.0, 0.0});
    const TiledGrid map = test::mapOf(world, poses);
    const LikelihoodField field(map, 0.05);
    const Pose2 previous{-3.0, 0.0, 0.0}, truth{-2.5, 0.2, 0.0};
    // Only a 180° forward scan with 8 m range: the corridor's far end is not seen.
    const auto scan = test::castScan(world, truth, 181, M_PI, 8.0);
    RbpfOptions o;
    o.sampleStepXY = 0.03;                   // a lattice wide enough to see the flat direction
    const Pose2 increment{0.45, 0.25, 0.0};  // odometry: 5 cm short, 5 cm too far left
    RandomStream random(3, 4, 5);
    const ProposalResult r = improvedProposal(field, scan, previous, increment, o, random);
    qInfo("corridor: pose %.3f %.3f, sd x %.4f y %.4f", r.pose.x, r.pose.y,
          std::sqrt(r.covariance(0, 0)), std::sqrt(r.covariance(1, 1)));
    QVERIFY(r.matched);
    QVERIFY(std::abs(r.pose.y - truth.y) < 0.015);           // across: from the walls
    QVERIFY(r.covariance(0, 0) > 4.0 * r.covariance(1, 1));  // along: from odometry only
    QVERIFY(std::abs(r.pose.x - (previous.x + increment.x)) < 0.1);
  }
  void wideMatchRecoversAWrongIncrement() {
    // Odometry 20° and 0.5 m off (a fast in-place turn with slip): the local match stays
    // in a wrong optimum; with wideMatch the branch-and-bound search finds the scan and
    // the proposal draws at the truth.
    const auto world = test::room();
    const Pose2 previous{0.0, 0.0, 0.0}, truth{0.5, 0.1, 0.1};
    RbpfOptions o;
    const TiledGrid map = test::mapOf(world, {previous, {-1.5, 1.0, 2.0}}, o.gridParams());
    const LikelihoodField field(map, o.sigma);
    const auto scan = test::castScan(world, truth);
    const Pose2 increment{1.1, -0.4, 0.1 + 0.4};
    RandomStream off(1, 2, 3);
    const ProposalResult local = improvedProposal(field, scan, previous, increment, o, off);
    o.wideMatch = true;
    RandomStream on(1, 2, 3);
    const ProposalResult wide = improvedProposal(field, scan, previous, increment, o, on);
    qInfo("local %.3f m %.3f rad; wide %.4f m %.4f rad",
          std::hypot(local.pose.x - truth.x, local.pose.y - truth.y),
          angleError(local.pose.theta, truth.theta),
          std::hypot(wide.pose.x - truth.x, wide.pose.y - truth.y),
          angleError(wide.pose.theta, truth.theta));
    QVERIFY(!local.recovered);
    QVERIFY(std::hypot(local.pose.x - truth.x, local.pose.y - truth.y) > 0.2);
    QVERIFY(wide.recovered && wide.matched);
    QVERIFY(std::hypot(wide.pose.x - truth.x, wide.pose.y - truth.y) < 0.02);
    QVERIFY(angleError(wide.pose.theta, truth.theta) < 0.01);
  }
  void wideMatchFarFromTheMotionModelIsRefused() {
    // The robot is where odometry says; its map holds the corridor's cross wall 1 m further
    // east than the scan sees it, and the scan also sees a box the map lacks: the local
    // match explains under half of the scan (0.48), and a pose one post period (1 m) along
    // the corridor explains the cross wall too (0.84). After 0.5 m of travel (σ_xy = 6 cm)
    // that jump is ~16 odometry σ: with wideMaxSigmas 6 it is refused unless the wide match
    // explains more than wideFarFraction 0.9, and the draw stays at the prediction; without
    // the bound the wide match takes it.
    const Pose2 previous{-0.5, 0.0, 0.0}, increment{0.5, 0.0, 0.0}, truth{0.0, 0.0, 0.0};
    RbpfOptions o;
    o.wideMatch = true;
    o.wideMatchBelow = 0.7;
    const TiledGrid map = test::mapOf(test::periodicCorridor(2.0),
                                      {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}, o.gridParams());
    const LikelihoodField field(map, o.sigma);
    auto seen = test::periodicCorridor(1.0);
    seen.push_back({{0.3, 0.7}, {0.9, 0.7}});  // the box's south face
    const auto scan = test::castScan(seen, truth, 181, std::numbers::pi);
    const double local = refineScan(field, scan, truth, o.match).matchedFraction;
    const double period = refineScan(field, scan, {1.0, 0.0, 0.0}, o.match).matchedFraction;
    const auto draw = [&](double maxSigmas, double farFraction) {
      o.wideMaxSigmas = maxSigmas;
      o.wideFarFraction = farFraction;
      RandomStream random(1, 2, 3);
      return improvedProposal(field, scan, previous, increment, o, random);
    };
    const ProposalResult unbounded = draw(0.0, 1.0), bounded = draw(6.0, 0.9);
    qInfo("explained: %.2f at the truth, %.2f one period on; unbounded x %.3f, bounded x %.3f",
          local, period, unbounded.pose.x, bounded.pose.x);
    QVERIFY(local < 0.5 && period > 0.8 && period < 0.9);
    QVERIFY(unbounded.recovered);
    QVERIFY(std::abs(unbounded.pose.x - 1.0) < 0.05);
    QVERIFY(!bounded.recovered && bounded.matched);
    QVERIFY(std::hypot(bounded.pose.x - truth.x, bounded.pose.y - truth.y) < 0.05);
    QVERIFY(draw(6.0, 0.8).recovered);  // it explains more than 0.8
  }
  void wideMatchBeyondTheBoundMustFitAlmostAll() {
    // wideMatchRecoversAWrongIncrement's odometry error (0.78 m and 0.4 rad after a
    // 1.2 m, 0.5 rad increment: σ_xy 0.18 m, σ_θ 0.22 rad) is 4.7 σ: within wideMaxSigmas 6
    // the wide match recovers it; beyond a bound of 4 it is refused, unless it explains
    // more than wideFarFraction (0.9) of the scan, as it does here (all of it).
    const auto world = test::room();
    const Pose2 previous{0.0, 0.0, 0.0}, truth{0.5, 0.1, 0.1};
    RbpfOptions o;
    o.wideMatch = true;
    const TiledGrid map = test::mapOf(world, {previous, {-1.5, 1.0, 2.0}}, o.gridParams());
    const LikelihoodField field(map, o.sigma);
    const auto scan = test::castScan(world, truth);
    const Pose2 increment{1.1, -0.4, 0.1 + 0.4};
    const auto draw = [&](double maxSigmas, double farFraction) {
      o.wideMaxSigmas = maxSigmas;
      o.wideFarFraction = farFraction;
      RandomStream random(1, 2, 3);
      return improvedProposal(field, scan, previous, increment, o, random);
    };
    const ProposalResult within = draw(6.0, 1.0), beyond = draw(4.0, 1.0), fits = draw(4.0, 0.9);
    QVERIFY(within.recovered);
    QVERIFY(std::hypot(within.pose.x - truth.x, within.pose.y - truth.y) < 0.02);
    QVERIFY(!beyond.recovered);
    QVERIFY(fits.recovered);
    QVERIFY(std::hypot(fits.pose.x - truth.x, fits.pose.y - truth.y) < 0.02);
  }
  void revisitTriggersTheWideMatch() {
    // The same wrong increment with the poor-match trigger off (wideMatchBelow 0): the
    // wide match runs only when the engine flags a revisit of old map. wideMaxSigmas 4,
    // which refuses this 4.7 σ move at a poor match, does not bound a revisit's.
    const auto world = test::room();
    const Pose2 previous{0.0, 0.0, 0.0}, truth{0.5, 0.1, 0.1};
    RbpfOptions o;
    o.wideMatch = true;
    o.wideMatchBelow = 0.0;
    o.wideMaxSigmas = 4.0;
    const TiledGrid map = test::mapOf(world, {previous, {-1.5, 1.0, 2.0}}, o.gridParams());
    const LikelihoodField field(map, o.sigma);
    const auto scan = test::castScan(world, truth);
    const Pose2 increment{1.1, -0.4, 0.1 + 0.4};
    RandomStream a(1, 2, 3), b(1, 2, 3);
    const ProposalResult plain =
        improvedProposal(field, scan, previous, increment, o, a, RevisitCue{});
    const ProposalResult revisit =
        improvedProposal(field, scan, previous, increment, o, b, RevisitCue{true, 0.0});
    QVERIFY(!plain.recovered);
    QVERIFY(std::hypot(plain.pose.x - truth.x, plain.pose.y - truth.y) > 0.2);
    QVERIFY(revisit.recovered);
    QVERIFY(std::hypot(revisit.pose.x - truth.x, revisit.pose.y - truth.y) < 0.02);
  }
  void oldMapClosesTheLoopAtARevisit() {
    // A revisit after 0.6 m and 2° of drift (rbpf_synthetic_world.h: revisitScene): the
    // revisit's wide match over the whole map keeps the drifted pose, the map written since
    // explaining the scan best there; with wideOldMap it is scored on the old map only and
    // the proposal draws at the true pose. A margin no match can reach keeps the local one.
    RbpfOptions o;
    o.wideMatch = true;
    o.wideMatchBelow = 0.0;  // the revisit trigger alone
    const test::RevisitScene s = test::revisitScene({0.6, -0.2, 0.03}, o.gridParams());
    const LikelihoodField field(s.map, o.sigma);
    const Pose2 previous = s.drifted * Pose2{-0.5, 0.0, 0.0}, increment{0.5, 0.0, 0.0};
    const RevisitCue cue{true, s.before};
    const auto error = [&](const Pose2& p) { return std::hypot(p.x - s.truth.x, p.y - s.truth.y); };
    RandomStream a(1, 2, 3), b(1, 2, 3), c(1, 2, 3);
    const ProposalResult whole = improvedProposal(field, s.scan, previous, increment, o, a, cue);
    o.wideOldMap = true;
    const ProposalResult old = improvedProposal(field, s.scan, previous, increment, o, b, cue);
    o.wideOldMapMargin = 1.0;
    const ProposalResult strict = improvedProposal(field, s.scan, previous, increment, o, c, cue);
    qInfo("whole map %.3f m; old map %.4f m %.4f rad; margin 1: %.3f m", error(whole.pose),
          error(old.pose), angleError(old.pose.theta, s.truth.theta), error(strict.pose));
    QVERIFY(error(whole.pose) > 0.2);
    QVERIFY(old.recovered && old.matched);
    QVERIFY(error(old.pose) < 0.02);
    QVERIFY(angleError(old.pose.theta, s.truth.theta) < 0.01);
    QVERIFY(!strict.recovered);
    QVERIFY(error(strict.pose) > 0.4);
  }
  void hessianCovarianceSpreadsAlongTheCorridor() {
    // The default lattice (±1 cm) cannot see that the corridor's axis is unconstrained;
    // the Laplace covariance (H + Σ_odo⁻¹)⁻¹ spreads along it as far as the odometry's
    // σ_xy and stays within a few millimetres across.
    const auto world = test::corridor();
    std::vector<Pose2> poses;
    for (double x = -12.0; x <= 8.0; x += 1.0) poses.push_back({x, 0.0, 0.0});
    const TiledGrid map = test::mapOf(world, poses);
    const LikelihoodField field(map, 0.05);
    const Pose2 previous{-3.0, 0.0, 0.0}, truth{-2.5, 0.2, 0.0};
    const auto scan = test::castScan(world, truth, 181, M_PI, 8.0);
    const Pose2 increment{0.45, 0.25, 0.0};
    RbpfOptions o;
    RandomStream a(3, 4, 5), b(3, 4, 5);
    const ProposalResult lattice = improvedProposal(field, scan, previous, increment, o, a);
    o.hessianCovariance = true;
    const ProposalResult laplace = improvedProposal(field, scan, previous, increment, o, b);
    const double sigmaXY = odometrySigmas(increment, o).x();
    qInfo("sd along/across: lattice %.4f / %.4f, Laplace %.4f / %.4f m (odometry %.4f m)",
          std::sqrt(lattice.covariance(0, 0)), std::sqrt(lattice.covariance(1, 1)),
          std::sqrt(laplace.covariance(0, 0)), std::sqrt(laplace.covariance(1, 1)), sigmaXY);
    QVERIFY(laplace.matched);
    QVERIFY(std::sqrt(lattice.covariance(0, 0)) < 0.3 * sigmaXY);
    QVERIFY(std::sqrt(laplace.covariance(0, 0)) > 0.7 * sigmaXY);
    QVERIFY(std::sqrt(laplace.covariance(1, 1)) < 0.01);
    QVERIFY(std::abs(laplace.pose.y - truth.y) < 0.015);
  }
  void emptyMapFallsBackToOdometry() {
    const TiledGrid map;
    const LikelihoodField field(map, 0.05);
    const auto scan = test::castScan(test::room(), Pose2{});
    RbpfOptions o;
    RandomStream random(1, 1, 1);
    const Pose2 increment{0.5, 0.0, 0.1};
    const ProposalResult r = improvedProposal(field, scan, Pose2{}, increment, o, random);
    QVERIFY(!r.matched);
    const Eigen::Vector2d s = odometrySigmas(increment, o);
    QVERIFY(std::abs(r.pose.x - 0.5) < 4 * s.x());
    QVERIFY(std::abs(r.pose.theta - 0.1) < 4 * s.y());
    QVERIFY(r.pose.x != 0.5);             // noise was drawn
    QVERIFY(r.mean == Pose2(increment));  // the mean is the odometry prediction
  }
};

QTEST_GUILESS_MAIN(TestRbpfProposal)
#include "test_rbpf_proposal.moc"
