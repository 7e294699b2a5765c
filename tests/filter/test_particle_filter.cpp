// Resamplers, effective sample size and log-weight normalisation.
#include <QtTest>

#include <cmath>
#include <vector>

#include "filter/particle_set.h"
#include "filter/resampler.h"

using namespace pfslam;

namespace {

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
    QCOMPARE(set.poses().size(), std::size_t(3));
    QVERIFY(std::abs(set.effectiveSampleSize() - 3.0) < 1e-12);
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
