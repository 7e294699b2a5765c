// (d) The ECE276A Kinect formulas on hand-computed values, one RGB-D frame projected
// through a camera looking straight down (every pixel's cell and colour known), the
// running-mean and latest blends, lattice-aligned growth, options parsing and errors.
#include <QtTest>

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "support/temp_dir.h"
#include "texture/kinect_model.h"
#include "texture/texture_export.h"
#include "texture/texture_grid.h"
#include "texture/texture_mapper.h"

using namespace pfslam;

namespace {

bool near(double a, double b, double tol = 1e-6) {
  return std::abs(a - b) < tol;
}

// A 5×5 depth camera 1 m above the ground looking straight down, image top towards body
// +x: optical x → body −y, optical y → body −x, optical z → body −z. fx = fy = 400 px,
// principal point (2, 2): pixel (u, v) sees the floor point body (−(v−2)/400, −(u−2)/400, 0).
RobotModel downLookingRobot() {
  RobotModel robot;
  robot.name = "down-looking test rig";
  Eigen::Matrix3d r;
  r << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = Eigen::Vector3d(0, 0, 1.0);
  robot.depthCameraToBody = t;
  robot.depthIntrinsics = PinholeIntrinsics{400.0, 400.0, 2.0, 2.0, 5, 5};
  return robot;
}

// RGB image whose pixel (col, row) holds BGR (col, row, 7), so a colour names its pixel.
cv::Mat pixelCodedRgb() {
  cv::Mat rgb(48, 64, CV_8UC3);
  for (int r = 0; r < rgb.rows; ++r) {
    for (int c = 0; c < rgb.cols; ++c) rgb.at<cv::Vec3b>(r, c) = cv::Vec3b(c, r, 7);
  }
  return rgb;
}

cv::Vec3b cellColour(const TextureImage& t, double x, double y) {
  const int col = static_cast<int>(std::floor((x - t.originX) / t.resolution));
  const int row = static_cast<int>(std::floor((y - t.originY) / t.resolution));
  return t.colour.at<cv::Vec3b>(row, col);
}

}  // namespace

class TestTextureFormulas : public QObject {
  Q_OBJECT
 private slots:
  void disparityToDepth() {
    // dd = −0.00304·d + 3.31, depth = 1.03/dd.
    QVERIFY(near(kinectDd(500), 1.79));
    QVERIFY(near(kinectDepth(kinectDd(500)), 0.5754189944));
    QVERIFY(near(kinectDd(800), 0.878));
    QVERIFY(near(kinectDepth(kinectDd(800)), 1.1731207289));
    QVERIFY(near(kinectDepth(kinectDd(1000)), 3.8148148148));
    QVERIFY(kinectDd(2047) < 0.0);  // the Kinect's "no reading" value has no depth
    QVERIFY(near(kinectDisparityForDepth(1.0), 750.0));
    QVERIFY(near(kinectDisparityForDepth(kinectDepth(kinectDd(800))), 800.0));
  }

  void disparityPixelToRgbPixel() {
    // rgb_i = (526.37·i + 19276 − 7877.07·dd)/585.051, rgb_j = (526.37·j + 16662)/585.051,
    // i = column, j = row.
    const cv::Point2d a = kinectRgbPixel(100, 200, 1.0);
    QVERIFY(near(a.x, 109.4535861) && near(a.y, 208.4194369));
    const cv::Point2d b = kinectRgbPixel(320, 240, kinectDd(800));
    QVERIFY(near(b.x, 309.0300376) && near(b.y, 244.4074106));
  }

  void raysPerPixel() {
    const RobotModel robot = downLookingRobot();
    const KinectRays rays(*robot.depthIntrinsics, *robot.depthCameraToBody, 5, 5, 2);
    QCOMPARE(rays.rays().size(), std::size_t{9});  // u, v ∈ {0, 2, 4}
    const KinectRays::Ray& r = rays.rays()[5];     // v = 2, u = 4
    QCOMPARE(r.u, 4);
    QCOMPARE(r.v, 2);
    QVERIFY(near(r.direction.x(), 0.0) && near(r.direction.y(), -2.0 / 400) &&
            near(r.direction.z(), -1.0));
    QVERIFY(near(r.rgbU0, (526.37 * 4 + 19276) / 585.051, 1e-4));
    QVERIFY(near(r.rgbV, (526.37 * 2 + 16662) / 585.051, 1e-4));
    QVERIFY(near(rays.origin().z(), 1.0));
  }

  // Every pixel at d = 750 (depth 1 m) hits the floor; the body pose (1.0012, 2.0013, π/2)
  // keeps the 2.5 mm spaced points off the 1 mm cell borders.
  void projectsDownLookingFrame() {
    TextureOptions o;
    o.resolution = 0.001;
    o.pixelStride = 1;
    o.growMargin = 0.0;
    TextureMapper mapper(o, downLookingRobot());
    RgbdFrame frame;
    frame.disparity = cv::Mat(5, 5, CV_16UC1, cv::Scalar(750));
    frame.rgb = pixelCodedRgb();
    const Pose2 pose{1.0012, 2.0013, std::numbers::pi / 2};
    QCOMPARE(mapper.integrateRgbd(frame, pose), std::size_t{25});
    const auto tex = mapper.image();
    QVERIFY(tex);
    QCOMPARE(cv::countNonZero(tex->observed), 25);
    const double dd = kinectDd(750);  // 1.03
    for (int v = 0; v < 5; ++v) {
      for (int u = 0; u < 5; ++u) {
        const Eigen::Vector2d body(-(v - 2) / 400.0, -(u - 2) / 400.0);
        const Eigen::Vector2d world = pose.transformPoint(body);
        const cv::Point2d rgb = kinectRgbPixel(u, v, dd);
        const cv::Vec3b expected(static_cast<int>(std::lround(rgb.x)),
                                 static_cast<int>(std::lround(rgb.y)), 7);
        QCOMPARE(cellColour(*tex, world.x(), world.y()), expected);
      }
    }
    // Pixel (4, 0) by hand: body (0.005, −0.005), world (1.0062, 2.0063); RGB column
    // round(22.678) = 23, row round(28.479) = 28.
    QCOMPARE(cellColour(*tex, 1.0062, 2.0063), cv::Vec3b(23, 28, 7));
  }

  void floorFilterDropsRaisedPoints() {
    TextureOptions o;
    o.resolution = 0.001;
    o.pixelStride = 1;
    TextureMapper mapper(o, downLookingRobot());
    RgbdFrame frame;
    // Depth 0.7 m from a camera 1 m up: points 0.3 m above the floor (a table), dropped.
    frame.disparity =
        cv::Mat(5, 5, CV_16UC1, cv::Scalar(std::lround(kinectDisparityForDepth(0.7))));
    frame.rgb = pixelCodedRgb();
    QCOMPARE(mapper.integrateRgbd(frame, Pose2{}), std::size_t{0});
    QVERIFY(!mapper.image());
  }

  void runningMeanAndLatest() {
    TextureGrid mean(1.0, TextureOptions::Blend::RunningMean, 0.0);
    TextureGrid latest(1.0, TextureOptions::Blend::Latest, 0.0);
    for (TextureGrid* g : {&mean, &latest}) {
      g->cover(0.0, 0.0, 2.5, 0.5);
      g->beginFrame();
      g->add(0.5, 0.5, cv::Vec3b(10, 20, 30));
      g->add(0.6, 0.4, cv::Vec3b(20, 40, 60));
      g->add(0.7, 0.3, cv::Vec3b(60, 90, 0));
      g->add(2.2, 0.1, cv::Vec3b(1, 2, 3));
      QCOMPARE(g->cellsWritten(), std::size_t{2});
      QCOMPARE(g->samples(0, 0), 3);
    }
    const auto m = mean.image();
    const auto l = latest.image();
    QCOMPARE(m->colour.at<cv::Vec3b>(0, 0), cv::Vec3b(30, 50, 30));  // (10+20+60)/3 …
    QCOMPARE(l->colour.at<cv::Vec3b>(0, 0), cv::Vec3b(60, 90, 0));
    QCOMPARE(m->colour.at<cv::Vec3b>(0, 2), cv::Vec3b(1, 2, 3));
    QCOMPARE(m->observed.at<std::uint8_t>(0, 0), std::uint8_t{255});
    QCOMPARE(m->observed.at<std::uint8_t>(0, 1), std::uint8_t{0});
  }

  void growsOnTheLattice() {
    TextureGrid g(0.05, TextureOptions::Blend::RunningMean, 0.0);
    g.cover(-0.01, -0.01, 0.01, 0.01);
    QVERIFY(near(g.originX(), -0.05) && near(g.originY(), -0.05));
    QCOMPARE(g.width(), 2);
    g.beginFrame();
    g.add(0.02, 0.03, cv::Vec3b(9, 9, 9));
    g.cover(1.02, -0.30, 1.02, 0.0);  // grows right and down
    QVERIFY(near(g.originX(), -0.05) && near(g.originY(), -0.30));
    QCOMPARE(g.width(), 22);  // cells −1 … 20
    const auto img = g.image();
    // The old sample keeps its world cell: x ∈ [0, 0.05), y ∈ [0, 0.05).
    QCOMPARE(img->colour.at<cv::Vec3b>(6, 1), cv::Vec3b(9, 9, 9));
    QCOMPARE(cv::countNonZero(img->observed), 1);
    // Origins stay integer multiples of the resolution.
    QVERIFY(near(std::remainder(img->originX, 0.05), 0.0, 1e-9));
    QVERIFY(near(std::remainder(img->originY, 0.05), 0.0, 1e-9));
  }

  // texture.png: map.pgm orientation (top row = largest y), alpha 0 where unobserved.
  void exportsPng() {
    TextureGrid g(1.0, TextureOptions::Blend::RunningMean, 0.0);
    g.cover(0.0, 0.0, 1.5, 2.5);  // 2 columns × 3 rows
    g.beginFrame();
    g.add(0.5, 0.5, cv::Vec3b(10, 20, 30));  // row 0 (lowest y)
    g.add(1.5, 2.5, cv::Vec3b(40, 50, 60));  // row 2 (largest y)
    test::TempDir dir;
    const auto file = dir / "texture.png";
    writeTexturePng(file, *g.image());
    const cv::Mat back = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    QCOMPARE(back.type(), CV_8UC4);
    QCOMPARE(back.rows, 3);
    QCOMPARE(back.at<cv::Vec4b>(2, 0), cv::Vec4b(10, 20, 30, 255));
    QCOMPARE(back.at<cv::Vec4b>(0, 1), cv::Vec4b(40, 50, 60, 255));
    QCOMPARE(back.at<cv::Vec4b>(1, 1)[3], std::uint8_t{0});
  }

  void parsesOptions() {
    TextureOptions o;
    const nlohmann::json j{{"blend", "latest"}, {"pixelStride", 4}, {"maxDepth", 12.5}};
    textureOptionTable().parse(j, o, "texture");
    QVERIFY(o.blend == TextureOptions::Blend::Latest);
    QCOMPARE(o.pixelStride, 4);
    QVERIFY(near(o.maxDepth, 12.5));
    TextureOptions back;
    const nlohmann::json written = toJson(o);
    textureOptionTable().parse(written, back, "texture");
    QVERIFY(back.blend == o.blend && back.pixelStride == 4 && near(back.maxDepth, 12.5));
  }

  void rejectsBadOptions() {
    const auto parse = [](const nlohmann::json& j) {
      TextureOptions o;
      textureOptionTable().parse(j, o, "texture");
    };
    const auto message = [&](const nlohmann::json& j) -> std::string {
      try {
        parse(j);
      } catch (const ConfigError& e) {
        return e.what();
      }
      return "";
    };
    QVERIFY(message({{"pixelStrid", 2}}).find("texture.pixelStrid") != std::string::npos);
    QVERIFY(message({{"stereoNumDisparities", 50}}).find("texture.stereoNumDisparities") !=
            std::string::npos);
    QVERIFY(message({{"blend", "median"}}).find("texture.blend") != std::string::npos);
    QVERIFY(message({{"minDepth", 9.0}}).find("texture.minDepth") != std::string::npos);
  }

  void reportsUnreadableImages() {
    test::TempDir dir;
    TextureMapper mapper(TextureOptions{}, downLookingRobot());
    RgbdFrame frame;
    frame.disparityPath = (dir / "missing.png").string();
    frame.rgbPath = (dir / "missing_rgb.png").string();
    try {
      mapper.integrateRgbd(frame, Pose2{});
      QFAIL("no DataError for a missing disparity file");
    } catch (const DataError& e) {
      QVERIFY(std::string(e.what()).find("missing.png") != std::string::npos);
    }
    // An 8-bit disparity image is not the Kinect's 16-bit format.
    const std::string eightBit = (dir / "disparity8.png").string();
    cv::imwrite(eightBit, cv::Mat(5, 5, CV_8UC1, cv::Scalar(7)));
    frame.disparityPath = eightBit;
    try {
      mapper.integrateRgbd(frame, Pose2{});
      QFAIL("no DataError for an 8-bit disparity image");
    } catch (const DataError& e) {
      QVERIFY(std::string(e.what()).find("16-bit") != std::string::npos);
    }
    // A robot without a depth camera cannot texture from RGB-D.
    TextureMapper blind(TextureOptions{}, RobotModel{});
    QVERIFY_THROWS_EXCEPTION(DataError, blind.integrateRgbd(RgbdFrame{}, Pose2{}));
    QVERIFY_THROWS_EXCEPTION(DataError, blind.integrateStereo(StereoFrame{}, Pose2{}));
  }
};

QTEST_GUILESS_MAIN(TestTextureFormulas)
#include "test_texture_formulas.moc"
