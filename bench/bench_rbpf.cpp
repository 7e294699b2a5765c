// rbpf kernels (Grisetti et al., T-RO 2007): integrating one 180-beam scan into a tiled
// copy-on-write map (cells/s), the same into a fresh copy of a shared map (the COW cost
// a particle pays after resampling), one scan refinement (correlative 3×3×3 search +
// Gauss–Newton) and one improved-proposal draw against the likelihood field.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "filter/random_stream.h"
#include "mapping/tiled_grid.h"
#include "observation/likelihood_field.h"
#include "observation/scan_refiner.h"
#include "slam/rbpf_proposal.h"

using namespace pfslam;

namespace {

// A 180-beam scan (1° steps) of a wavy room around the origin, and a map of it from a
// few nearby poses.
struct World {
  std::vector<Eigen::Vector2f> hits;
  TiledGrid grid;
  World() : grid(RbpfOptions{}.gridParams()) {
    for (int i = 0; i < 180; ++i) {
      const double a = -M_PI / 2 + i * M_PI / 180.0;
      const double r = 3.0 + 2.0 * std::abs(std::sin(3.0 * a)) + 0.5 * std::cos(7.0 * a);
      hits.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)));
    }
    for (int k = 0; k < 20; ++k) {
      grid.integrate(Eigen::Vector2f::Zero(), hits, {}, Pose2{0.01 * k, -0.005 * k, 0.002 * k},
                     20.0);
    }
  }
};

const World& world() {
  static const World w;
  return w;
}

void BM_TiledIntegrate(benchmark::State& state) {
  TiledGrid grid = world().grid;
  int k = 0;
  for (auto _ : state) {
    grid.integrate(Eigen::Vector2f::Zero(), world().hits, {}, Pose2{0.001 * (k % 7), 0.0, 0.0},
                   20.0);
    ++k;
  }
  state.SetItemsProcessed(state.iterations() * 180);  // beams
}
BENCHMARK(BM_TiledIntegrate);

void BM_TiledIntegrateIntoSharedCopy(benchmark::State& state) {
  for (auto _ : state) {
    TiledGrid copy = world().grid;  // shares every tile: the first writes clone
    copy.integrate(Eigen::Vector2f::Zero(), world().hits, {}, Pose2{0.02, 0.01, 0.01}, 20.0);
    benchmark::DoNotOptimize(copy.revision());
  }
  state.SetItemsProcessed(state.iterations() * 180);
}
BENCHMARK(BM_TiledIntegrateIntoSharedCopy);

void BM_RefineScan(benchmark::State& state) {
  const LikelihoodField field(world().grid, 0.05);
  const ScanRefinerOptions o;
  for (auto _ : state) {
    const RefinedMatch m = refineScan(field, world().hits, Pose2{0.06, -0.04, 0.02}, o);
    benchmark::DoNotOptimize(m.pose.x);
  }
}
BENCHMARK(BM_RefineScan);

void BM_ImprovedProposal(benchmark::State& state) {
  const LikelihoodField field(world().grid, 0.05);
  const RbpfOptions o;
  std::uint64_t step = 0;
  for (auto _ : state) {
    RandomStream random(1, step++, 0);
    const ProposalResult r =
        improvedProposal(field, world().hits, Pose2{}, Pose2{0.5, 0.02, 0.03}, o, random);
    benchmark::DoNotOptimize(r.logEta);
  }
}
BENCHMARK(BM_ImprovedProposal);

}  // namespace

BENCHMARK_MAIN();
