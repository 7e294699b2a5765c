// SLAM kernels: laser-grid correlation (particle-beam evaluations per second, each one a
// 9×9 window of one beam endpoint for one yaw hypothesis), a full particle update of
// 100 particles, and ray-casting one scan into the grid.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "mapping/occupancy_grid.h"
#include "observation/correlation_matcher.h"

using namespace pfslam;

namespace {

// A 20 m × 20 m world of random wall segments mapped from a few poses, and one
// 180-beam scan (1° steps) of it from the middle.
struct World {
  OccupancyGrid grid{MappingOptions{}};
  PreparedScan scan;
  World() {
    for (int i = 0; i < 180; ++i) {
      const double a = -M_PI / 2 + i * M_PI / 180.0;
      const double r = 3.0 + 2.0 * std::abs(std::sin(3.0 * a)) + 0.5 * std::cos(7.0 * a);
      scan.hits.emplace_back(static_cast<float>(r * std::cos(a)),
                             static_cast<float>(r * std::sin(a)));
    }
    for (int k = 0; k < 20; ++k) grid.integrate(scan, Pose2{0.01 * k, -0.005 * k, 0.002 * k});
  }
};

const World& world() {
  static const World w;
  return w;
}

void BM_CorrelationMatch(benchmark::State& state) {
  CorrelationOptions o;  // 9×9 cells × 5 yaw offsets
  const CorrelationMatcher matcher(o);
  CorrelationWorkspace work;
  const World& w = world();
  double sum = 0.0;
  for (auto _ : state) {
    const MatchResult r = matcher.match(w.grid, w.scan.hits, Pose2{0.03, -0.02, 0.01}, work);
    sum += r.score;
    benchmark::DoNotOptimize(sum);
  }
  // One item = one beam endpoint scored over the whole 9×9 window for one yaw offset.
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(w.scan.hits.size()) *
                          o.yawOffsets);
  state.counters["cells_per_item"] = matcher.windowSide() * matcher.windowSide();
}
BENCHMARK(BM_CorrelationMatch);

void BM_UpdateOf100Particles(benchmark::State& state) {
  const CorrelationMatcher matcher(CorrelationOptions{});
  CorrelationWorkspace work;
  const World& w = world();
  std::vector<Pose2> particles;
  for (int i = 0; i < 100; ++i)
    particles.push_back({0.002 * (i % 10), 0.003 * (i / 10), 0.0005 * i});
  for (auto _ : state) {
    double sum = 0.0;
    for (const Pose2& p : particles) sum += matcher.match(w.grid, w.scan.hits, p, work).score;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 100 * static_cast<int64_t>(w.scan.hits.size()) * 5);
}
BENCHMARK(BM_UpdateOf100Particles)->Unit(benchmark::kMillisecond);

void BM_IntegrateScan(benchmark::State& state) {
  OccupancyGrid grid{MappingOptions{}};
  const World& w = world();
  for (auto _ : state) grid.integrate(w.scan, Pose2{0.0, 0.0, 0.0});
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(w.scan.hits.size()));
}
BENCHMARK(BM_IntegrateScan);

}  // namespace

BENCHMARK_MAIN();
