// Simulator kernels: world generation, true path, LiDAR scans, one Kinect frame, and
// the whole demo dataset (the out-of-the-box demo's start-up cost).
#include <benchmark/benchmark.h>

#include "sim/demo_dataset.h"
#include "sim/sim_sensors.h"

namespace {

using namespace pfslam;
using namespace pfslam::sim;

void BM_WorldGenerate(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(SimWorld::generate(1));
}
BENCHMARK(BM_WorldGenerate)->Unit(benchmark::kMillisecond);

void BM_PathDrive(benchmark::State& state) {
  const SimWorld w = SimWorld::generate(1);
  for (auto _ : state) benchmark::DoNotOptimize(SimPath::drive(w.layout().route, {}));
}
BENCHMARK(BM_PathDrive)->Unit(benchmark::kMillisecond);

// 100 LiDAR scans (1081 beams each); items = scans.
void BM_LidarScans(benchmark::State& state) {
  const Simulation sim(demoOptions(1));
  std::vector<double> times;
  for (int k = 0; k < 100; ++k) times.push_back(1.0 + k);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        simulateScans(sim.world(), sim.path(), sim.robot(), times, 0.0, SensorOptions{}, 1));
  }
  state.SetItemsProcessed(state.iterations() * 100);
}
BENCHMARK(BM_LidarScans)->Unit(benchmark::kMillisecond);

void BM_RenderRgbdFrame(benchmark::State& state) {
  const Simulation sim(demoOptions(1));
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.renderFrame(k, 10.0 + static_cast<double>(k)));
    ++k;
  }
}
BENCHMARK(BM_RenderRgbdFrame)->Unit(benchmark::kMillisecond);

void BM_DemoDataset(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(makeDemoDataset(1));
}
BENCHMARK(BM_DemoDataset)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
