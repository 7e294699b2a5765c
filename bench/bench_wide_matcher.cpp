// Wide-window branch-and-bound scan matcher (observation/branch_bound_matcher.h; Olson
// ICRA 2009, Hess et al. ICRA 2016 §V): a 361-beam scan of a room with a pillar and an
// alcove, guessed 0.6 m and 23° off, searched over ±1 m × ±30° at full resolution
// (5 cm, Hess's yaw step). Kernels: the likelihood-score raster of the search region, the
// max-pyramid over it, the branch-and-bound search alone, the whole wideMatch() call, and
// brute force over the same lattice (every pose scored, for the speed-up). BM_OldMapMatch:
// the loop-closing search of a revisit (oldMapMatch(): old-map score raster, pyramid,
// branch and bound, runner-up and local best) in the synthetic corridor revisit, 0.6 m and
// 2° of drift, rbpf presets' field (0.15 m).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "observation/branch_bound_matcher.h"
#include "rbpf_synthetic_world.h"  // tests/slam: the synthetic room and its ray caster

using namespace pfslam;

namespace {

struct Case {
  std::vector<Eigen::Vector2f> scan;
  TiledGrid map;
  Pose2 guess;
  WideMatchOptions options;
  WideMatchLattice lattice;
  int cx0 = 0, cy0 = 0, width = 0, height = 0;
  Case() {
    const auto world = test::room();
    map = test::mapOf(world, {{0.0, 0.0, 0.0}, {-1.5, 1.0, 2.0}, {2.0, 1.5, -1.0}});
    const Pose2 truth{0.4, 0.3, 0.2};
    scan = test::castScan(world, truth);
    guess = {truth.x + 0.6, truth.y - 0.5, truth.theta + 0.4};
    lattice = wideMatchLattice(scan, guess, map.resolution(), options);
    wideMatchRegion(lattice, cx0, cy0, width, height);
  }
};

const Case& scene() {
  static const Case c;
  return c;
}

void BM_WideScoreRaster(benchmark::State& state) {
  const Case& c = scene();
  for (auto _ : state) {
    const ScoreRaster r = likelihoodScores(c.map, 0.05, c.cx0, c.cy0, c.width, c.height);
    benchmark::DoNotOptimize(r.values.data());
  }
  state.SetItemsProcessed(state.iterations() * c.width * c.height);  // cells
}
BENCHMARK(BM_WideScoreRaster)->Unit(benchmark::kMillisecond);

void BM_WidePyramid(benchmark::State& state) {
  const Case& c = scene();
  const ScoreRaster r = likelihoodScores(c.map, 0.05, c.cx0, c.cy0, c.width, c.height);
  for (auto _ : state) {
    const MaxPyramid p(r, wideMatchLevels(c.lattice));
    benchmark::DoNotOptimize(&p.level(p.levels() - 1));
  }
  state.counters["levels"] = wideMatchLevels(c.lattice);
}
BENCHMARK(BM_WidePyramid)->Unit(benchmark::kMillisecond);

void BM_WideBranchAndBound(benchmark::State& state) {
  const Case& c = scene();
  const MaxPyramid p(likelihoodScores(c.map, 0.05, c.cx0, c.cy0, c.width, c.height),
                     wideMatchLevels(c.lattice));
  long nodes = 0;
  for (auto _ : state) {
    const WideMatchResult r = branchAndBoundMatch(p, c.lattice, c.guess);
    nodes = r.nodesScored;
    benchmark::DoNotOptimize(r.score);
  }
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["yaws"] = static_cast<double>(c.lattice.yaws.size());
}
BENCHMARK(BM_WideBranchAndBound)->Unit(benchmark::kMillisecond);

void BM_WideMatchWhole(benchmark::State& state) {
  const Case& c = scene();
  for (auto _ : state) {
    const WideMatchResult r = wideMatch(c.map, 0.05, c.scan, c.guess, c.options);
    benchmark::DoNotOptimize(r.score);
  }
}
BENCHMARK(BM_WideMatchWhole)->Unit(benchmark::kMillisecond);

void BM_WideBruteForce(benchmark::State& state) {
  const Case& c = scene();
  const ScoreRaster r = likelihoodScores(c.map, 0.05, c.cx0, c.cy0, c.width, c.height);
  for (auto _ : state) {
    const WideMatchResult m = bruteForceMatch(r, c.lattice, c.guess);
    benchmark::DoNotOptimize(m.score);
  }
  const double side = 2.0 * c.lattice.window + 1.0;
  state.counters["poses"] = side * side * static_cast<double>(c.lattice.yaws.size());
}
BENCHMARK(BM_WideBruteForce)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_OldMapMatch(benchmark::State& state) {
  TiledGridParams params;
  params.maxDistance = 0.15;
  static const test::RevisitScene s = test::revisitScene({0.6, -0.2, 0.03}, params);
  const WideMatchOptions o;  // ±1 m × ±30°
  for (auto _ : state) {
    const OldMapMatch m = oldMapMatch(s.map, 0.05, s.scan, s.drifted, s.drifted, o, s.before);
    benchmark::DoNotOptimize(m.candidate.score);
  }
}
BENCHMARK(BM_OldMapMatch)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
