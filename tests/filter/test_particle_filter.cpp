// The filter skeleton (filter/particle_filter.h, particle_set.h, log_weights.h,
// motion_gate.h): resamplers, effective sample size, log-weight normalisation, the
// resampling decision, keep-the-best, the resampler choice and the motion gate, over a
// pose state and over a state that is not a pose.
#include <QtTest>

#include <cmath>
#include <vector>

#include <memory>

#include "filter/local_mean.h"
#include "filter/motion_gate.h"
#include "filter/particle_filter.h"
#include "filter/particle_set.h"
#include "filter/resampler.h"
#include "geometry/pose2.h"

using namespace pfslam;

namespace {

// A particle state that is not a pose: a label and a shared payload (like rbpf's
// copy-on-write maps), to check that the skeleton copies states and releases old ones.
struct Tagged {
  int label = 0;
  std::shared_ptr<int> payload;
};

std::vector<int> counts(const std::vector<std::size_t>& drawn, std::size_t n) {
  std::vector<int> c(n, 0);
  for (std::size_t i : drawn) ++c[i];
  return c;
}

}  // namespace

class TestParticleFilter : public QObject {
  Q_OBJECT
 private slots:
  void systematicAndStratifiedCountsForKnownWeights() {
    // Weights [0.5, 0.25, 0.25] with N = 4: each particle of weight w·N integral is drawn
    // exactly w·N times by systematic resampling, whatever the offset; stratified draws
    // within one stratum per particle here too since the strata align with the weights.
    const std::vector<double> w{0.5, 0.25, 0.25};
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
      std::vector<std::size_t> drawn;
      RandomStream r1(seed, 0, 0);
      resampleIndices(w, 4, ResampleMethod::Systematic, r1, drawn);
      QCOMPARE(counts(drawn, 3), (std::vector<int>{2, 1, 1}));
      RandomStream r2(seed, 0, 0);
      resampleIndices(w, 4, ResampleMethod::Stratified, r2, drawn);
      QCOMPARE(counts(drawn, 3), (std::vector<int>{2, 1, 1}));
    }
  }
  void systematicCountsAreFloorOrCeil() {
    const std::vector<double> w{0.1, 0.45, 0.3, 0.15};
    for (std::uint64_t seed = 1; seed <= 50; ++seed) {
      std::vector<std::size_t> drawn;
      RandomStream r(seed, 3, 7);
      resampleIndices(w, 10, ResampleMethod::Systematic, r, drawn);
      const auto c = counts(drawn, 4);
      for (std::size_t i = 0; i < w.size(); ++i) {
        QVERIFY(c[i] == int(std::floor(10 * w[i] + 1e-9)) ||
                c[i] == int(std::ceil(10 * w[i] - 1e-9)));
      }
      QVERIFY(std::is_sorted(drawn.begin(), drawn.end()));
    }
  }
  void multinomialDrawsFollowWeights() {
    const std::vector<double> w{0.7, 0.0, 0.3};
    std::vector<std::size_t> drawn;
    RandomStream r(9, 0, 0);
    resampleIndices(w, 10000, ResampleMethod::Multinomial, r, drawn);
    const auto c = counts(drawn, 3);
    QCOMPARE(c[1], 0);                               // a zero weight is never drawn
    QVERIFY(std::abs(c[0] / 10000.0 - 0.7) < 0.02);  // 4.6 binomial standard deviations
  }
  void effectiveSampleSizeOfKnownWeights() {
    QCOMPARE(effectiveSampleSize({0.25, 0.25, 0.25, 0.25}), 4.0);
    QCOMPARE(effectiveSampleSize({1.0, 0.0, 0.0}), 1.0);
    QVERIFY(std::abs(effectiveSampleSize({0.5, 0.25, 0.25}) - 1.0 / 0.375) < 1e-12);
  }
  void logWeightsNormaliseWithoutUnderflow() {
    ParticleSet set(3, Pose2{});
    set.logWeights() = {-1000.0, -1000.0 + std::log(2.0), -1000.0 + std::log(5.0)};
    set.normalise();
    const auto w = set.weights();
    QVERIFY(std::abs(w[0] - 0.125) < 1e-12 && std::abs(w[1] - 0.25) < 1e-12 &&
            std::abs(w[2] - 0.625) < 1e-12);
    QCOMPARE(set.bestIndex(), std::size_t(2));
    QVERIFY(std::abs(set.effectiveSampleSize() - 1.0 / (0.125 * 0.125 + 0.0625 + 0.390625)) < 1e-9);
    set.select({2, 2, 0});
    QCOMPARE(set.states().size(), std::size_t(3));
    QVERIFY(std::abs(set.effectiveSampleSize() - 3.0) < 1e-12);
  }
  void filterResamplesOnlyBelowTheRatio() {
    FilterOptions o;
    o.particles = 4;
    o.resampleRatio = 0.5;  // resample when N_eff < 2
    ParticleFilter<Pose2> f(o, 7);
    f.reset(Pose2{});
    // w = [0.4, 0.3, 0.2, 0.1]: N_eff = 1 / 0.3 = 3.33, no resampling.
    const std::vector<double> likelihoods{0.4, 0.3, 0.2, 0.1};
    for (std::size_t i = 0; i < 4; ++i) f.weigh(i, std::log(likelihoods[i]));
    f.normalise();
    QCOMPARE(f.bestIndex(), std::size_t(0));
    ResampleOutcome r = f.resampleIfDue(1);
    QVERIFY(!r.resampled);
    QVERIFY(std::abs(r.neff - 1.0 / 0.3) < 1e-12);
    // Multiply by [1e-6, 1e-6, 1, 1e-6]: particle 2 dominates, N_eff ≈ 1 < 2.
    for (std::size_t i = 0; i < 4; ++i) f.weigh(i, i == 2 ? 0.0 : std::log(1e-6));
    f.normalise();
    QCOMPARE(f.bestIndex(), std::size_t(2));
    f.states()[2].x = 5.0;  // mark the best particle
    r = f.resampleIfDue(2);
    QVERIFY(r.resampled);
    QVERIFY(r.neff < 1.01);
    // Every copy is of particle 2, weights are equal, and the best is a copy of it.
    for (const Pose2& p : f.states()) QCOMPARE(p.x, 5.0);
    QVERIFY(std::abs(f.effectiveSampleSize() - 4.0) < 1e-12);
    QCOMPARE(f.best().x, 5.0);
  }
  void keepTheBestFollowsTheBestParticlesFirstCopy() {
    FilterOptions o;
    o.particles = 8;
    o.resampleRatio = 1.0;  // always resample
    ParticleFilter<Tagged> f(o, 3);
    f.reset(Tagged{});
    for (std::size_t i = 0; i < 8; ++i) {
      f.states()[i].label = int(i);
      f.weigh(i, i == 5 ? std::log(0.3) : std::log(0.1));
    }
    f.normalise();
    QCOMPARE(f.bestIndex(), std::size_t(5));
    QVERIFY(f.resampleIfDue(0).resampled);
    QCOMPARE(f.best().label, 5);
    // The best is the FIRST copy of particle 5 (ascending draws: copies are contiguous).
    const std::size_t best = f.bestIndex();
    QVERIFY(best == 0 || f.states()[best - 1].label != 5);
  }
  void selectReleasesTheOldStates() {
    auto payload = std::make_shared<int>(1);
    ParticleSet<Tagged> set(3, Tagged{0, payload});
    QCOMPARE(payload.use_count(), 4L);
    set.states()[1].payload = std::make_shared<int>(2);
    set.select({1, 1, 1});
    // Particles 0 and 2 are gone: nothing but `payload` itself still holds it.
    QCOMPARE(payload.use_count(), 1L);
    QCOMPARE(*set.states()[0].payload, 2);
  }
  void resamplerChoiceIsHonoured() {
    // The same weights and seed give different draws for different resamplers: the
    // filter uses the one the options name (rbpf used to hard-code stratified).
    auto drawLabels = [](ResampleMethod method) {
      FilterOptions o;
      o.particles = 50;
      o.resampleRatio = 1.0;
      o.resampler = method;
      ParticleFilter<Tagged> f(o, 11);
      f.reset(Tagged{});
      for (std::size_t i = 0; i < 50; ++i) {
        f.states()[i].label = int(i);
        f.weigh(i, std::log(1.0 + double(i % 7)));
      }
      f.normalise();
      f.resampleIfDue(4);
      std::vector<int> labels;
      for (const Tagged& t : f.states()) labels.push_back(t.label);
      return labels;
    };
    const auto stratified = drawLabels(ResampleMethod::Stratified);
    const auto systematic = drawLabels(ResampleMethod::Systematic);
    const auto multinomial = drawLabels(ResampleMethod::Multinomial);
    QVERIFY(stratified != systematic);
    QVERIFY(stratified != multinomial);
    // Each equals the resampler called directly with the filter's stream (seed, step, N).
    std::vector<double> w;
    for (std::size_t i = 0; i < 50; ++i) w.push_back(1.0 + double(i % 7));
    double sum = 0.0;
    for (double x : w) sum += x;
    for (double& x : w) x /= sum;
    RandomStream random(11, 4, 50);
    std::vector<std::size_t> drawn;
    resampleIndices(w, 50, ResampleMethod::Systematic, random, drawn);
    QCOMPARE(systematic, std::vector<int>(drawn.begin(), drawn.end()));
  }
  void motionGateRules() {
    MotionGate gate({.distance = 0.5, .angle = 0.2, .period = 2.0, .maxTurnRate = 1.0});
    QVERIFY(gate.due(0.0));  // before the first update
    gate.restart(0.0);
    QVERIFY(!gate.due(0.1));
    gate.addIncrement(Pose2{0.3, 0.0, 0.05});
    gate.addIncrement(Pose2{-0.1, 0.0, -0.05});  // the path length and |turn| add up
    QVERIFY(std::abs(gate.travelled() - 0.4) < 1e-12 && std::abs(gate.turned() - 0.1) < 1e-12);
    QVERIFY(!gate.due(1.0));
    gate.addIncrement(Pose2{0.1, 0.0, 0.0});
    QVERIFY(gate.due(1.0));  // 0.5 m
    gate.restart(1.0);
    gate.addIncrement(Pose2{0.0, 0.0, 0.25});
    QVERIFY(gate.due(1.1));  // 0.25 rad
    gate.restart(1.1);
    QVERIFY(!gate.due(3.0));
    QVERIFY(gate.due(3.1));       // 2 s since the last update
    QVERIFY(gate.due(1.2, 1.5));  // a turn faster than 1 rad/s
    QVERIFY(!gate.due(1.2, 0.5));
    // A displacement replaces the sum: the pose came back to where it was.
    gate.addIncrement(Pose2{0.6, 0.0, 0.0});
    gate.setDisplacement(0.1, -0.1);
    QVERIFY(!gate.due(1.2));
    // Zero thresholds disable their criterion; distance and angle both 0: every scan.
    MotionGate angleOnly({.distance = 0.0, .angle = 0.2});
    angleOnly.restart(0.0);
    angleOnly.addIncrement(Pose2{10.0, 0.0, 0.0});
    QVERIFY(!angleOnly.due(100.0));
    MotionGate everyScan{MotionGateThresholds{}};
    everyScan.restart(0.0);
    QVERIFY(everyScan.due(0.0));
  }
  // filter/local_mean.h: the weighted mean of the poses within the radius of the best one,
  // heading through the ±π seam; a pose farther away (another mode) does not count.
  void localMeanIsTheWeightedMeanAroundTheBest() {
    const double pi = std::acos(-1.0);
    const std::vector<Pose2> poses{
        {1.0, 2.0, pi - 0.01}, {1.1, 2.0, -pi + 0.01}, {0.9, 2.0, pi - 0.03}, {6.0, 2.0, 0.0}};
    const std::vector<double> w{0.3, 0.2, 0.3, 0.2};
    const Pose2 m = localMean(poses, w, 0, 0.5);
    QVERIFY(std::abs(m.x - (1.0 + (0.2 * 0.1 - 0.3 * 0.1) / 0.8)) < 1e-12);
    QVERIFY(std::abs(m.y - 2.0) < 1e-12);
    // heading differences from the best: 0, +0.02 (across the seam), −0.02
    const double expected = pi - 0.01 + (0.2 * 0.02 - 0.3 * 0.02) / 0.8;
    QVERIFY(std::abs(m.theta - expected) < 1e-12);
    QCOMPARE(localMean(poses, w, 0, 0.0), poses[0]);  // radius 0: the best pose itself
    // The far pose joins once the radius reaches it.
    const Pose2 all = localMean(poses, w, 0, 10.0);
    QVERIFY(std::abs(all.x - (0.3 * 1.0 + 0.2 * 1.1 + 0.3 * 0.9 + 0.2 * 6.0)) < 1e-12);
  }
  void randomStreamsDependOnlyOnTheirKey() {
    RandomStream a(5, 10, 3), b(5, 10, 3), c(5, 10, 4), d(5, 11, 3);
    const auto x = a.next();
    QCOMPARE(x, b.next());
    QVERIFY(x != c.next());
    QVERIFY(x != d.next());
  }
};

QTEST_GUILESS_MAIN(TestParticleFilter)
#include "test_particle_filter.moc"
