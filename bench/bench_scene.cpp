// Map view repaint rate: MapScene::update() with a new snapshot (1000 × 1000 grid,
// 100 particles, a 500-pose trajectory, a 360-point scan) + Render() of a persistent
// 1280 × 800 offscreen window, as the GUI does on each coalesced repaint. The "fps"
// counter is frames per second. Needs an X server (xvfb-run) like the scene tests.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "scene/map_scene.h"

namespace {

using namespace pfslam;

std::shared_ptr<GridImage> makeGrid(float phase) {
  auto grid = std::make_shared<GridImage>();
  grid->width = grid->height = 1000;
  grid->logOdds.resize(1000 * 1000);
  for (int r = 0; r < 1000; ++r)
    for (int c = 0; c < 1000; ++c)
      grid->logOdds[static_cast<std::size_t>(r) * 1000 + c] =
          4.0f * std::sin(0.02f * static_cast<float>(c) + phase) *
          std::cos(0.03f * static_cast<float>(r));
  return grid;
}

std::shared_ptr<Snapshot> makeSnapshot(const std::shared_ptr<const GridImage>& grid, int frame) {
  auto s = std::make_shared<Snapshot>();
  s->engine = "pf";
  s->grid = grid;
  const double t = 0.01 * frame;
  for (int i = 0; i < 500; ++i)
    s->trajectory.push_back(
        {i * 0.1, Pose2{25 + 15 * std::cos(0.01 * i + t), 25 + 15 * std::sin(0.01 * i + t), 0}});
  s->bestPose = s->trajectory.back().pose;
  for (int i = 0; i < 100; ++i) {
    s->particles.push_back(
        {s->bestPose.x + 0.05 * (i % 10), s->bestPose.y + 0.05 * (i / 10), 0.1 * i});
    s->weights.push_back((1.0 + (i + frame) % 7) / 400.0);
  }
  for (int k = 0; k < 360; ++k)
    s->scanWorld.emplace_back(static_cast<float>(s->bestPose.x + 8 * std::cos(k * 0.01745)),
                              static_cast<float>(s->bestPose.y + 8 * std::sin(k * 0.01745)));
  s->scansProcessed = 500;
  return s;
}

void BM_MapSceneUpdateAndRender(benchmark::State& state) {
  const std::shared_ptr<const GridImage> grids[2] = {makeGrid(0.0f), makeGrid(1.0f)};
  MapScene scene;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(1280, 800);
  window->AddRenderer(scene.renderer());
  int frame = 0;
  scene.update(SceneInput{makeSnapshot(grids[0], 0), nullptr, {}, nullptr});
  window->Render();
  for (auto _ : state) {
    state.PauseTiming();
    ++frame;
    const auto snapshot = makeSnapshot(grids[frame % 2], frame);
    state.ResumeTiming();
    scene.update(SceneInput{snapshot, nullptr, {}, nullptr});
    window->Render();
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  window->RemoveRenderer(scene.renderer());
}
BENCHMARK(BM_MapSceneUpdateAndRender)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);

void BM_MapSceneUpdateOnly(benchmark::State& state) {
  const std::shared_ptr<const GridImage> grids[2] = {makeGrid(0.0f), makeGrid(1.0f)};
  MapScene scene;
  int frame = 0;
  for (auto _ : state) {
    state.PauseTiming();
    ++frame;
    const auto snapshot = makeSnapshot(grids[frame % 2], frame);
    state.ResumeTiming();
    scene.update(SceneInput{snapshot, nullptr, {}, nullptr});
  }
}
BENCHMARK(BM_MapSceneUpdateOnly)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
