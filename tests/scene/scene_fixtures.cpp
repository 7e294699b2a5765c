#include "scene_fixtures.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

namespace pfslam::test {

std::shared_ptr<GridImage> makeBlockGrid() {
  auto grid = std::make_shared<GridImage>();
  grid->resolution = 0.1;
  grid->width = grid->height = 100;
  grid->logOdds.assign(100 * 100, kFree);
  for (int row = 0; row < 100; ++row)
    for (int col = 0; col < 100; ++col) {
      float& l = grid->logOdds[static_cast<std::size_t>(row) * 100 + col];
      if (col >= 60) l = kUnknown;
      if (col >= 20 && col < 40 && row >= 20 && row < 40) l = kOccupied;
    }
  return grid;
}

std::shared_ptr<Snapshot> makeBlockSnapshot() {
  auto s = std::make_shared<Snapshot>();
  s->engine = "pf";
  s->grid = makeBlockGrid();
  for (int i = 0; i <= 50; ++i) s->trajectory.push_back({i * 0.1, Pose2{0.5 + 0.1 * i, 8.5, 0.0}});
  s->bestPose = s->trajectory.back().pose;
  s->scansProcessed = s->trajectory.size();
  return s;
}

namespace {

// Room: walls on the border of [0, 10] × [0, 8] m, a pillar at [4.5, 5.5] × [3.5, 4.5].
bool isWall(double x, double y) {
  const bool border = x < 0.2 || x > 9.8 || y < 0.2 || y > 7.8;
  const bool pillar = x > 4.5 && x < 5.5 && y > 3.5 && y < 4.5;
  return border || pillar;
}

std::shared_ptr<GridImage> makeRoomGrid() {
  auto grid = std::make_shared<GridImage>();
  grid->resolution = 0.05;
  grid->originX = -1.0;
  grid->originY = -1.0;
  grid->width = 240;
  grid->height = 200;
  grid->logOdds.assign(static_cast<std::size_t>(grid->width) * grid->height, kUnknown);
  for (int row = 0; row < grid->height; ++row)
    for (int col = 0; col < grid->width; ++col) {
      const double x = grid->originX + (col + 0.5) * grid->resolution;
      const double y = grid->originY + (row + 0.5) * grid->resolution;
      if (x < 0.0 || x > 10.0 || y < 0.0 || y > 8.0) continue;
      // Observed cells get confident values, the far corner stays partly unknown.
      const double confidence = std::clamp(1.5 + 0.4 * (10.0 - x), 0.5, 5.0);
      float& l = grid->logOdds[static_cast<std::size_t>(row) * grid->width + col];
      l = static_cast<float>(isWall(x, y) ? confidence : -confidence);
    }
  return grid;
}

// The loop the robot drives: an ellipse around the pillar, t in [0, 1].
Pose2 loopPose(double t) {
  const double a = 2.0 * std::numbers::pi * t;
  return Pose2{5.0 + 3.2 * std::cos(a), 4.0 + 2.4 * std::sin(a), a + 0.5 * std::numbers::pi};
}

}  // namespace

RoomRun makeRoomRun() {
  RoomRun run;
  run.groundTruth = std::make_shared<GroundTruth>();
  run.primary = std::make_shared<Snapshot>();
  run.compared = std::make_shared<Snapshot>();
  run.primary->engine = "pf";
  run.compared->engine = "dr";
  run.primary->grid = run.compared->grid = makeRoomGrid();
  const int steps = 160;
  double neff = 100.0;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / (steps + 10);
    const Pose2 truth = loopPose(t);
    run.groundTruth->poses.push_back({i * 0.5, truth});
    // PF: a small periodic error; DR: a growing drift in heading and scale.
    const Pose2 pf{truth.x + 0.05 * std::sin(0.3 * i), truth.y + 0.05 * std::cos(0.2 * i),
                   truth.theta};
    const double drift = 0.004 * i;
    const Pose2 dr{5.0 + (truth.x - 5.0) * (1.0 + drift) + 0.6 * drift,
                   4.0 + (truth.y - 4.0) * (1.0 - 0.5 * drift), truth.theta + 0.5 * drift};
    run.primary->trajectory.push_back({i * 0.5, pf});
    run.compared->trajectory.push_back({i * 0.5, dr});
    StepStats s;
    s.step = static_cast<std::size_t>(i);
    s.t = i * 0.5;
    s.updated = true;
    // N_eff decays by 12 % per scan and is reset to N = 100 when it falls below N/2.
    neff *= 0.88;
    s.resampled = neff < 50.0;
    s.neff = neff;
    if (s.resampled) neff = 100.0;
    s.predictMs = 0.2 + 0.05 * (i % 3);
    s.updateMs = 4.0 + 0.5 * std::sin(0.1 * i);
    s.mapMs = 1.5;
    s.resampleMs = s.resampled ? 0.3 : 0.0;
    s.bestPose = pf;
    run.primaryHistory.add(s, std::hypot(pf.x - truth.x, pf.y - truth.y), 0.0);
    StepStats d = s;
    d.neff = 1.0;
    d.bestPose = dr;
    run.comparedHistory.add(d, std::hypot(dr.x - truth.x, dr.y - truth.y), 0.5 * drift);
  }
  run.primaryHistory.engine = "pf";
  run.primaryHistory.particleCount = 100;
  run.comparedHistory.engine = "dr";
  run.primary->bestPose = run.primary->trajectory.back().pose;
  run.compared->bestPose = run.compared->trajectory.back().pose;
  run.primary->scansProcessed = run.compared->scansProcessed = run.primary->trajectory.size();
  // 100 particles on a 10 × 10 lattice around the robot, weights a Gaussian of distance.
  double sum = 0.0;
  for (int i = 0; i < 100; ++i) {
    const double dx = 0.12 * (i % 10 - 4.5), dy = 0.12 * (i / 10 - 4.5);
    const Pose2& b = run.primary->bestPose;
    run.primary->particles.push_back({b.x + dx, b.y + dy, b.theta + 0.02 * (i % 7 - 3)});
    const double w = std::exp(-(dx * dx + dy * dy) / (2.0 * 0.2 * 0.2));
    run.primary->weights.push_back(w);
    sum += w;
  }
  for (double& w : run.primary->weights) w /= sum;
  // A scan from the final pose: rays hitting the room's walls and the pillar.
  const Pose2& p = run.primary->bestPose;
  for (int k = 0; k < 180; ++k) {
    const double a = p.theta - 0.5 * std::numbers::pi + k * std::numbers::pi / 180.0;
    for (double r = 0.1; r < 12.0; r += 0.02) {
      const double x = p.x + r * std::cos(a), y = p.y + r * std::sin(a);
      if (isWall(x, y)) {
        run.primary->scanWorld.emplace_back(static_cast<float>(x), static_cast<float>(y));
        break;
      }
    }
  }
  return run;
}

cv::Point worldToPixel(const Bounds2& b, int width, int height, double x, double y) {
  const double cx = 0.5 * (b.xmin + b.xmax), cy = 0.5 * (b.ymin + b.ymax);
  const double halfW = 0.5 * (b.xmax - b.xmin), halfH = 0.5 * (b.ymax - b.ymin);
  const double aspect = static_cast<double>(width) / height;
  const double scale = std::max(halfH, halfW / aspect) + 0.04 * std::max(halfW, halfH);
  const double metresPerPixel = 2.0 * scale / height;
  const double col = 0.5 * width + (x - cx) / metresPerPixel;
  const double rowUp = 0.5 * height + (y - cy) / metresPerPixel;
  return {static_cast<int>(std::floor(col)), static_cast<int>(std::floor(height - rowUp))};
}

SceneOptions plainOptions() {
  SceneOptions o;
  o.showLegend = false;
  o.showScaleBar = false;
  o.showParticles = false;
  o.showRobot = false;
  o.showScan = false;
  o.trajectoryWidth = 5.0;
  return o;
}

int colourDistance(const cv::Vec3b& rgb, const Rgb& colour) {
  int d = 0;
  for (int c = 0; c < 3; ++c)
    d = std::max(
        d, std::abs(static_cast<int>(rgb[c]) - static_cast<int>(std::lround(255.0 * colour[c]))));
  return d;
}

}  // namespace pfslam::test
