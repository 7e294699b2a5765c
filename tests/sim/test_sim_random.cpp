// The simulator's and the filter's random streams share one SplitMix64 + Box–Muller
// implementation (common/split_mix64.h). The values below were produced by the two
// separate implementations they replaced: seeded simulations and filter runs (and the
// measured numbers in tests/sim, tests/slam and tests/texture) depend on these exact
// bit streams.
#include <QtTest>

#include <cstdint>

#include "common/split_mix64.h"
#include "filter/random_stream.h"
#include "sim/sim_random.h"

using namespace pfslam;

class TestSimRandom : public QObject {
  Q_OBJECT
 private slots:
  void simStreamIsUnchanged() {
    sim::SimRandom s(1, 0);
    QCOMPARE(s.nextBits(), std::uint64_t{9295787946882599277ULL});
    QCOMPARE(s.nextBits(), std::uint64_t{8782556420248384571ULL});
    QCOMPARE(s.normal(), -0.19388035674762344);
    QCOMPARE(s.normal(), 0.27645660333817995);
    QCOMPARE(s.uniform(), 0.20124788801034776);
    QCOMPARE(sim::makeStream(7, sim::SimStream::Lidar, 3).nextBits(),
             std::uint64_t{15331194611686294487ULL});
  }
  void filterStreamIsUnchanged() {
    RandomStream r(1, 2, 3);
    QCOMPARE(r.next(), std::uint64_t{1321962074176129191ULL});
    QCOMPARE(r.gaussian(), -1.2443798979455361);
    QCOMPARE(r.gaussian(), 1.5594600978960786);
  }
  // Both are the same SplitMix64 sequence from their seed state.
  void bothAreOneSplitMix64Sequence() {
    const std::uint64_t state =
        sim::SimRandom::mix(5 ^ sim::SimRandom::mix(9 + 0x632be59bd9b4e019ULL));
    sim::SimRandom s(5, 9);
    SplitMix64Stream a(state);
    RandomStream r(4, 5, 6);
    SplitMix64Stream b(streamSeed(4, 5, 6));
    for (int k = 0; k < 100; ++k) {
      QCOMPARE(s.nextBits(), a.next());
      QCOMPARE(s.normal(), a.gaussian());
      QCOMPARE(r.uniform(), b.uniform());
    }
  }
};

QTEST_GUILESS_MAIN(TestSimRandom)
#include "test_sim_random.moc"
