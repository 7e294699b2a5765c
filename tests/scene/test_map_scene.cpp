// MapScene rendered offscreen: pixels of a known grid, trajectory, style switch,
// in-place updates, particle colours, camera helpers, scale bar rounding.
#include <QtTest>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "scene/camera_2d.h"
#include "scene/detail/polyline_layer.h"
#include "scene/detail/scale_bar.h"
#include "scene/map_scene.h"
#include "scene/offscreen_render.h"
#include "scene_fixtures.h"

using namespace pfslam;
using namespace pfslam::test;

namespace {

constexpr int kSize = 400;
const Bounds2 kBox{0.0, 10.0, 0.0, 10.0};

cv::Vec3b pixelAt(const cv::Mat& image, double x, double y) {
  const cv::Point p = worldToPixel(kBox, image.cols, image.rows, x, y);
  return image.at<cv::Vec3b>(p.y, p.x);
}

int grey(const cv::Vec3b& p) {
  return (p[0] + p[1] + p[2]) / 3;
}

// Distance, metres, from (x, y) to the nearest segment of a polyline.
double distanceToPolyline(const std::vector<std::array<double, 2>>& line, double x, double y) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double ax = line[i][0], ay = line[i][1];
    const double dx = line[i + 1][0] - ax, dy = line[i + 1][1] - ay;
    const double len2 = dx * dx + dy * dy;
    const double t = len2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(x - (ax + t * dx), y - (ay + t * dy)));
  }
  return best;
}

cv::Mat render(MapScene& scene) {
  scene.fitCamera(kBox);
  return renderToImage(scene, kSize, kSize);
}

}  // namespace

class TestMapScene : public QObject {
  Q_OBJECT

 private slots:
  void gridGreyLevelsAndTrajectoryColour() {
    MapScene scene;
    scene.setOptions(plainOptions());
    SceneInput in;
    in.primary = makeBlockSnapshot();
    scene.update(in);
    const cv::Mat image = render(scene);
    QCOMPARE(image.cols, kSize);
    QCOMPARE(image.rows, kSize);
    QCOMPARE(image.type(), CV_8UC3);
    QVERIFY(grey(pixelAt(image, 3.0, 3.0)) <= 5);    // occupied block: black
    QVERIFY(grey(pixelAt(image, 1.0, 1.0)) >= 250);  // free: white
    QVERIFY(grey(pixelAt(image, 5.0, 1.0)) >= 250);
    QVERIFY(std::abs(grey(pixelAt(image, 8.0, 5.0)) - 127) <= 4);  // unknown: mid grey
    QVERIFY(colourDistance(pixelAt(image, 3.0, 8.5), ScenePalette{}.pfTrajectory) <= 20);
    QVERIFY(grey(pixelAt(image, 3.0, 7.5)) >= 250);  // 1 m off the line: free again
  }

  void deadReckoningPrimaryUsesItsColour() {
    MapScene scene;
    scene.setOptions(plainOptions());
    auto dr = makeBlockSnapshot();
    dr->engine = "dr";
    SceneInput in;
    in.primary = dr;
    scene.update(in);
    const cv::Mat image = render(scene);
    QVERIFY(colourDistance(pixelAt(image, 3.0, 8.5), ScenePalette{}.drTrajectory) <= 20);
  }

  void secondaryAndGroundTruthTrajectories() {
    MapScene scene;
    scene.setOptions(plainOptions());
    auto dr = std::make_shared<Snapshot>();
    dr->engine = "dr";
    auto gt = std::make_shared<GroundTruth>();
    for (int i = 0; i <= 50; ++i) {
      dr->trajectory.push_back({i * 0.1, Pose2{0.5 + 0.1 * i, 6.5, 0.0}});
      gt->poses.push_back({i * 0.1, Pose2{0.5 + 0.1 * i, 5.0, 0.0}});
    }
    SceneInput in;
    in.primary = makeBlockSnapshot();
    in.secondary = dr;
    in.groundTruth = gt;
    scene.update(in);
    const cv::Mat image = render(scene);
    const ScenePalette palette;
    QVERIFY(colourDistance(pixelAt(image, 3.0, 8.5), palette.pfTrajectory) <= 20);
    QVERIFY(colourDistance(pixelAt(image, 3.0, 6.5), palette.drTrajectory) <= 20);
    QVERIFY(colourDistance(pixelAt(image, 1.0, 5.0), palette.groundTruth) <= 20);
    // Hiding a layer through the options removes it without a new update().
    SceneOptions o = plainOptions();
    o.showDrTrajectory = false;
    scene.setOptions(o);
    QVERIFY(grey(pixelAt(render(scene), 3.0, 6.5)) >= 250);
  }

  void thresholdedStyleWithoutRecomputation() {
    auto grid = makeBlockGrid();
    // p(occupied) = 0.27 (below freeThreshold 0.35) and 0.57 (between the thresholds).
    for (int row = 60; row < 80; ++row)
      for (int col = 0; col < 20; ++col) grid->logOdds[row * 100 + col] = -1.0f;
    for (int row = 60; row < 80; ++row)
      for (int col = 30; col < 50; ++col) grid->logOdds[row * 100 + col] = 0.3f;
    auto snap = std::make_shared<Snapshot>();
    snap->grid = grid;
    MapScene scene;
    SceneOptions o = plainOptions();
    scene.setOptions(o);
    scene.update(SceneInput{snap, nullptr, {}, nullptr});
    cv::Mat image = render(scene);
    const int lowProb = grey(pixelAt(image, 1.0, 7.0)), midProb = grey(pixelAt(image, 4.0, 7.0));
    QVERIFY(std::abs(lowProb - 186) <= 5);  // 255 · (1 − 0.269)
    QVERIFY(std::abs(midProb - 109) <= 5);  // 255 · (1 − 0.574)
    o.gridStyle = GridStyle::Thresholded;
    scene.setOptions(o);
    image = render(scene);
    QVERIFY(grey(pixelAt(image, 1.0, 7.0)) >= 250);                // free class
    QVERIFY(std::abs(grey(pixelAt(image, 4.0, 7.0)) - 127) <= 3);  // unknown class
    QVERIFY(grey(pixelAt(image, 3.0, 3.0)) <= 3);                  // occupied class
  }

  void updateReplacesGridAndTrajectory() {
    MapScene scene;
    scene.setOptions(plainOptions());
    auto first = makeBlockSnapshot();
    scene.update(SceneInput{first, nullptr, {}, nullptr});
    QVERIFY(grey(pixelAt(render(scene), 3.0, 3.0)) <= 5);
    // A new snapshot: the block moved to x ∈ [4, 6), the trajectory to y = 1 m.
    auto second = std::make_shared<Snapshot>(*first);
    auto grid = makeBlockGrid();
    for (int row = 20; row < 40; ++row)
      for (int col = 0; col < 60; ++col)
        grid->logOdds[row * 100 + col] = col >= 40 ? kOccupied : kFree;
    second->grid = grid;
    for (auto& p : second->trajectory) p.pose.y = 1.0;
    scene.update(SceneInput{second, nullptr, {}, nullptr});
    const cv::Mat image = render(scene);
    QVERIFY(grey(pixelAt(image, 3.0, 3.0)) >= 250);
    QVERIFY(grey(pixelAt(image, 5.0, 3.0)) <= 5);
    QVERIFY(grey(pixelAt(image, 3.0, 8.5)) >= 250);
    QVERIFY(colourDistance(pixelAt(image, 3.0, 1.0), ScenePalette{}.pfTrajectory) <= 20);
  }

  void particlesColouredByWeight() {
    auto snap = makeBlockSnapshot();
    snap->particles = {Pose2{1.0, 5.0, 0.0}, Pose2{4.0, 5.0, 0.0}, Pose2{5.0, 6.0, 0.0}};
    snap->weights = {0.8, 0.1, 0.1};
    MapScene scene;
    SceneOptions o = plainOptions();
    o.showParticles = true;
    o.showWeightBar = false;
    o.particleSize = 1.0;
    scene.setOptions(o);
    scene.update(SceneInput{snap, nullptr, {}, nullptr});
    const cv::Mat image = render(scene);
    // Inside each dart (0.2 m ahead, 0.05 m left of its centre): viridis max / min.
    QVERIFY(colourDistance(pixelAt(image, 1.2, 5.05), {0.992, 0.906, 0.145}) <= 12);
    QVERIFY(colourDistance(pixelAt(image, 4.2, 5.05), {0.267, 0.004, 0.329}) <= 12);
    QVERIFY(grey(pixelAt(image, 2.0, 5.0)) >= 250);  // between particles: free grid
  }

  void singlePoseIsNoParticleCloud() {
    // Dead reckoning reports its one pose as a "particle": no dart is drawn for it.
    auto snap = makeBlockSnapshot();
    snap->particles = {Pose2{1.0, 5.0, 0.0}};
    snap->weights = {1.0};
    MapScene scene;
    SceneOptions o = plainOptions();
    o.showParticles = true;
    o.particleSize = 1.0;
    scene.setOptions(o);
    scene.update(SceneInput{snap, nullptr, {}, nullptr});
    const cv::Mat image = render(scene);
    QVERIFY(grey(pixelAt(image, 1.2, 5.05)) >= 250);  // free grid where the dart would be
  }

  void legendAndScaleBarAreDrawn() {
    MapScene scene;
    SceneOptions o;  // defaults: legend and scale bar on
    scene.setOptions(o);
    scene.update(SceneInput{makeBlockSnapshot(), nullptr, {}, nullptr});
    const cv::Mat image = render(scene);
    // Legend (top left): the PF line symbol's colour appears there.
    const cv::Mat legend = image(cv::Rect(0, 0, kSize / 2, kSize / 5));
    int symbolPixels = 0, scalePixels = 0;
    for (int r = 0; r < legend.rows; ++r)
      for (int c = 0; c < legend.cols; ++c)
        symbolPixels += colourDistance(legend.at<cv::Vec3b>(r, c), o.palette.pfTrajectory) <= 20;
    QVERIFY(symbolPixels > 20);
    // Scale bar (bottom left): black bar pixels over a region that is free (white) map.
    const cv::Mat corner = image(cv::Rect(0, kSize - kSize / 8, kSize / 2, kSize / 8));
    for (int r = 0; r < corner.rows; ++r)
      for (int c = 0; c < corner.cols; ++c) scalePixels += grey(corner.at<cv::Vec3b>(r, c)) < 30;
    QVERIFY(scalePixels > 50);
  }

  void scaleBarRoundLengths() {
    QCOMPARE(detail::niceScaleLength(7.3), 5.0);
    QCOMPARE(detail::niceScaleLength(4.99), 2.0);
    QCOMPARE(detail::niceScaleLength(1.0), 1.0);
    QVERIFY(std::abs(detail::niceScaleLength(0.33) - 0.2) < 1e-12);
    QVERIFY(std::abs(detail::niceScaleLength(180.0) - 100.0) < 1e-9);
    QCOMPARE(detail::scaleLabel(5.0), std::string("5 m"));
    QCOMPARE(detail::scaleLabel(0.2), std::string("20 cm"));
    QCOMPARE(detail::scaleLabel(2000.0), std::string("2 km"));
  }

  void cameraZoomKeepsPointUnderCursor() {
    MapScene scene;
    vtkRenderer* r = scene.renderer();
    fitCamera2d(r, kBox, 400, 300);
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    pixelToWorld2d(r, 100, 50, 400, 300, x0, y0);
    const double scale = r->GetActiveCamera()->GetParallelScale();
    zoomCamera2d(r, 2.0, 100, 50, 400, 300);
    pixelToWorld2d(r, 100, 50, 400, 300, x1, y1);
    QVERIFY(std::abs(x1 - x0) < 1e-9 && std::abs(y1 - y0) < 1e-9);
    QVERIFY(std::abs(r->GetActiveCamera()->GetParallelScale() - scale / 2.0) < 1e-12);
    // Panning by 30 px right moves the focal point 30 px worth of metres left.
    double f0[3], f1[3];
    r->GetActiveCamera()->GetFocalPoint(f0);
    const double metresPerPixel = 2.0 * r->GetActiveCamera()->GetParallelScale() / 300;
    panCamera2d(r, 30, 0, 300);
    r->GetActiveCamera()->GetFocalPoint(f1);
    QVERIFY(std::abs((f0[0] - f1[0]) - 30 * metresPerPixel) < 1e-9);
    QVERIFY(std::abs(f0[1] - f1[1]) < 1e-12);
  }

  void trajectoriesSimplifiedWithinTolerance() {
    // Two laps of a 3 m circle at 100 Hz sampling (3 mm apart), ending exactly where
    // they start, then a 2 m straight run: every pose stays within the tolerance of
    // the drawn line, the straight run keeps its two ends, and the loop is not
    // collapsed by its coincident end points.
    std::vector<TimedPose> poses;
    const int lap = 6283;
    for (int i = 0; i <= 2 * lap; ++i) {
      const double a = 2.0 * M_PI * i / lap;
      poses.push_back({0.01 * i, Pose2{10.0 + 3.0 * std::cos(a), 5.0 + 3.0 * std::sin(a), 0.0}});
    }
    poses.back().pose = poses.front().pose;
    detail::PolylineLayer closed(0.0);
    closed.set(poses);
    const auto loop = closed.drawnPoints();
    QVERIFY(loop.size() > 20);
    QVERIFY(loop.size() < poses.size() / 20);
    for (const TimedPose& p : poses)
      QVERIFY(distanceToPolyline(loop, p.pose.x, p.pose.y) <=
              detail::PolylineLayer::kSimplifyTolerance + 1e-6);
    for (int i = 1; i <= 2000; ++i)
      poses.push_back({100.0 + 0.01 * i, Pose2{13.0 + 0.001 * i, 5.0, 0.0}});
    detail::PolylineLayer open(0.0);
    open.set(poses);
    const auto line = open.drawnPoints();
    QVERIFY(std::abs(line.back()[0] - 15.0) < 1e-6 && std::abs(line.back()[1] - 5.0) < 1e-6);
    // The straight run keeps its end only.
    QCOMPARE(std::count_if(line.begin(), line.end(), [](const auto& p) { return p[0] > 13.001; }),
             std::ptrdiff_t{1});
    // A jittery estimate (±4 mm noise around a slow 5 m arc), as a filter's path looks.
    std::vector<TimedPose> noisy;
    std::uint64_t state = 12345;
    auto jitter = [&state] {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return 0.008 * (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5);
    };
    for (int i = 0; i < 5000; ++i) {
      const double a = 1e-4 * i;
      noisy.push_back(
          {0.1 * i, Pose2{5.0 * std::cos(a) + jitter(), 5.0 * std::sin(a) + jitter(), 0}});
    }
    detail::PolylineLayer rough(0.0);
    rough.set(noisy);
    const auto roughLine = rough.drawnPoints();
    QVERIFY(roughLine.size() < noisy.size());
    for (const TimedPose& p : noisy)
      QVERIFY(distanceToPolyline(roughLine, p.pose.x, p.pose.y) <=
              detail::PolylineLayer::kSimplifyTolerance + 1e-6);
    const Bounds2 b = open.bounds();
    QVERIFY(std::abs(b.xmin - 7.0) < 1e-6 && std::abs(b.xmax - 15.0) < 1e-9);
  }

  void dataBoundsCoverObservedCells() {
    MapScene scene;
    scene.update(SceneInput{makeBlockSnapshot(), nullptr, {}, nullptr});
    const Bounds2 b = scene.dataBounds();
    // Observed (non-zero) cells span x ∈ [0, 6) m, y ∈ [0, 10) m.
    QVERIFY(std::abs(b.xmin - 0.0) < 1e-9 && std::abs(b.xmax - 6.0) < 1e-9);
    QVERIFY(std::abs(b.ymin - 0.0) < 1e-9 && std::abs(b.ymax - 10.0) < 1e-9);
  }
};

QTEST_GUILESS_MAIN(TestMapScene)
#include "test_map_scene.moc"
