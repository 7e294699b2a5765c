// Texture-mapping kernels (issue 6 targets): one 640×480 Kinect frame into the texture
// grid (< 10 ms) and one 1280×560 KAIST Bayer stereo pair to floor points and texture
// cells (< 200 ms). CPU time is the whole process's (all threads).
#include <benchmark/benchmark.h>

#include <cmath>
#include <optional>

#include <opencv2/imgcodecs.hpp>

#include "common/data_locator.h"
#include "io/kaist_loader.h"
#include "sim/sim_robot.h"
#include "texture/kinect_model.h"
#include "texture/stereo_processor.h"
#include "texture/texture_mapper.h"

using namespace pfslam;

namespace {

// A Kinect frame of a flat floor seen by `robot`'s depth camera: every pixel whose ray
// meets the floor within 10 m gets its (rounded) disparity, the rest 2047 (no reading);
// a random RGB image.
RgbdFrame floorFrame(const RobotModel& robot) {
  const PinholeIntrinsics& k = *robot.depthIntrinsics;
  const Eigen::Isometry3d& camera = *robot.depthCameraToBody;
  RgbdFrame f;
  f.disparity = cv::Mat(k.height, k.width, CV_16UC1);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const Eigen::Vector3d ray =
          camera.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      const double depth = ray.z() < 0 ? -camera.translation().z() / ray.z() : 1e9;
      f.disparity.at<std::uint16_t>(v, u) =
          depth < 10.0 ? static_cast<std::uint16_t>(std::lround(kinectDisparityForDepth(depth)))
                       : std::uint16_t{2047};
    }
  }
  f.rgb = cv::Mat(k.height, k.width, CV_8UC3);
  cv::RNG(7).fill(f.rgb, cv::RNG::UNIFORM, 0, 256);
  return f;
}

void rgbdFrameToTexture(benchmark::State& state) {
  const RobotModel robot = sim::makeSimRobotModel();
  const RgbdFrame frame = floorFrame(robot);
  TextureOptions o;
  o.pixelStride = static_cast<int>(state.range(0));
  TextureMapper mapper(o, robot);
  double x = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(mapper.integrateRgbd(frame, Pose2{x, 0.5 * x, 0.1 * x}));
    x += 0.01;
  }
}
BENCHMARK(rgbdFrameToTexture)
    ->Arg(2)
    ->Arg(1)
    ->ArgName("stride")
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

struct KaistPair {
  RobotModel robot;
  StereoFrame frame;
};

std::optional<KaistPair> kaistPair() {
  const auto left = findDataFile("kaist_car/stereo_sample/image_left.png");
  const auto right = findDataFile("kaist_car/stereo_sample/image_right.png");
  const auto param = findDataFile("kaist_car/param");
  if (!left || !right || !param) return std::nullopt;
  KaistPair p;
  p.robot = readKaistCalibration(*param);
  p.frame.left = cv::imread(left->string(), cv::IMREAD_UNCHANGED);
  p.frame.right = cv::imread(right->string(), cv::IMREAD_UNCHANGED);
  return p;
}

// args: matcher (0 SGBM, 1 BM), matching scale in percent.
void stereoPairToTexture(benchmark::State& state) {
  const auto pair = kaistPair();
  if (!pair) {
    state.SkipWithError("KAIST stereo sample not found under PFSLAM_DATA");
    return;
  }
  TextureOptions o;
  o.stereoMatcher =
      state.range(0) == 0 ? TextureOptions::StereoMatcher::Sgbm : TextureOptions::StereoMatcher::Bm;
  o.stereoBlockSize = state.range(0) == 0 ? 5 : 11;
  o.stereoScale = static_cast<double>(state.range(1)) / 100.0;
  o.stereoNumDisparities = state.range(1) == 100 ? 128 : 64;
  o.maxDepth = 15.0;
  TextureMapper mapper(o, pair->robot);
  std::size_t cells = 0;
  for (auto _ : state) cells = mapper.integrateStereo(pair->frame, Pose2{});
  state.counters["cells"] = static_cast<double>(cells);
}
BENCHMARK(stereoPairToTexture)
    ->Args({0, 50})
    ->Args({1, 50})
    ->Args({0, 100})
    ->ArgNames({"bm", "scale%"})
    ->MeasureProcessCPUTime()  // SGBM runs on OpenCV's thread pool
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
