// Stereo depth (report 002, §III-H): (b) a synthetic rectified pair of a known slanted
// plane, rendered here with known K and baseline and mosaicked to Bayer BGGR, gives its
// depth back through debayer → rectify → SGBM → z = f·b/d; (c) the real KAIST sample pair
// gives a mostly valid road disparity whose points lie on the calibration's ground plane.
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "io/kaist_loader.h"
#include "support/test_data.h"
#include "texture/stereo_processor.h"

using namespace pfslam;

namespace {

// Synthetic rig: 640×480, f = 700 px, principal point (320, 240), baseline 0.5 m; the
// plane Z = z0 + slope·Y (left optical frame, metres) carries a random colour texture
// (1 cm texels).
constexpr int kW = 640, kH = 480;
constexpr double kF = 700.0, kCx = 320.0, kCy = 240.0, kB = 0.5, kZ0 = 8.0, kSlope = 0.3;

double planeDepth(double v) {
  return kZ0 / (1.0 - kSlope * (v - kCy) / kF);
}

cv::Mat randomTexture() {
  cv::Mat tex(2048, 2048, CV_8UC3);
  cv::RNG rng(12345);
  rng.fill(tex, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(tex, tex, cv::Size(0, 0), 1.0);
  return tex;
}

// Renders the view of a camera at (cameraX, 0, 0), axes parallel to the left camera's.
cv::Mat renderView(const cv::Mat& tex, double cameraX) {
  cv::Mat mapX(kH, kW, CV_32F), mapY(kH, kW, CV_32F);
  for (int v = 0; v < kH; ++v) {
    const double z = planeDepth(v);
    for (int u = 0; u < kW; ++u) {
      const double x = cameraX + (u - kCx) / kF * z, y = (v - kCy) / kF * z;
      mapX.at<float>(v, u) = static_cast<float>(x / 0.01 + tex.cols / 2.0);
      mapY.at<float>(v, u) = static_cast<float>(y / 0.01 + tex.rows / 2.0);
    }
  }
  cv::Mat out;
  cv::remap(tex, out, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return out;
}

// BGGR mosaic: row 0 = B G B G…, row 1 = G R G R… (the KAIST "BG" pattern).
cv::Mat mosaicBggr(const cv::Mat& bgr) {
  cv::Mat raw(bgr.size(), CV_8UC1);
  for (int v = 0; v < bgr.rows; ++v) {
    for (int u = 0; u < bgr.cols; ++u) {
      const int channel = (v % 2 == 0) ? (u % 2 == 0 ? 0 : 1) : (u % 2 == 0 ? 1 : 2);
      raw.at<std::uint8_t>(v, u) = bgr.at<cv::Vec3b>(v, u)[channel];
    }
  }
  return raw;
}

StereoCalibration syntheticCalibration() {
  StereoCalibration c;
  c.width = kW;
  c.height = kH;
  c.baseline = kB;
  c.leftK = (cv::Mat_<double>(3, 3) << kF, 0, kCx, 0, kF, kCy, 0, 0, 1);
  c.rightK = c.leftK.clone();
  c.leftD = cv::Mat::zeros(1, 5, CV_64F);
  c.rightD = c.leftD.clone();
  c.leftR = cv::Mat::eye(3, 3, CV_64F);
  c.rightR = c.leftR.clone();
  c.leftP = (cv::Mat_<double>(3, 4) << kF, 0, kCx, 0, 0, kF, kCy, 0, 0, 0, 1, 0);
  c.rightP = (cv::Mat_<double>(3, 4) << kF, 0, kCx, -kF * kB, 0, kF, kCy, 0, 0, 0, 1, 0);
  return c;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

// Fraction of valid disparities among the pixels of `region` (CV_8UC1 mask).
double validFraction(const cv::Mat& disparity, const cv::Mat& region) {
  const cv::Mat valid = (disparity > 0.0F) & region;
  return static_cast<double>(cv::countNonZero(valid)) / cv::countNonZero(region);
}

struct PlaneFit {
  Eigen::Vector3d normal;  // unit, z component >= 0
  double offset = 0.0;     // n·p = offset
  double rms = 0.0;        // RMS of the point-to-plane distances, metres
};

PlaneFit fitPlane(const std::vector<Eigen::Vector3f>& pts) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p.cast<double>();
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);  // ascending eigenvalues
  PlaneFit fit;
  fit.normal = eig.eigenvectors().col(0);
  if (fit.normal.z() < 0) fit.normal = -fit.normal;
  fit.offset = fit.normal.dot(mean);
  fit.rms = std::sqrt(eig.eigenvalues()(0) / static_cast<double>(pts.size()));
  return fit;
}

// The points within `band` metres of `fit`'s plane.
std::vector<Eigen::Vector3f> inliers(const std::vector<Eigen::Vector3f>& pts, const PlaneFit& fit,
                                     double band) {
  std::vector<Eigen::Vector3f> out;
  for (const auto& p : pts) {
    if (std::abs(fit.normal.dot(p.cast<double>()) - fit.offset) <= band) out.push_back(p);
  }
  return out;
}

}  // namespace

class TestStereoDepth : public QObject {
  Q_OBJECT
 private slots:
  // The BGGR mosaic of a uniform colour debayers back to that colour (Bayer code check).
  void debayerKeepsColour() {
    const cv::Mat bgr(64, 64, CV_8UC3, cv::Scalar(30, 90, 220));  // orange: B 30, G 90, R 220
    const cv::Mat back = StereoProcessor::debayer(mosaicBggr(bgr));
    const cv::Scalar m = cv::mean(back(cv::Rect(8, 8, 48, 48)));
    QVERIFY2(std::abs(m[0] - 30) < 1 && std::abs(m[1] - 90) < 1 && std::abs(m[2] - 220) < 1,
             qPrintable(QString("mean BGR %1 %2 %3").arg(m[0]).arg(m[1]).arg(m[2])));
  }

  // (b) Depth of the synthetic slanted plane (z 7.3…8.9 m, d ≈ 44 px), at full and at
  // half matching scale. Measured: median |Δz|/z 0.36 % (full) / 0.72 % (half), 95th
  // percentile 0.88 % / 1.63 %, valid 100 % of the matchable area. Bounds: median 1.5 %,
  // 95th 4 %, valid 90 %: SGBM's subpixel error of ~¼ px is 0.6 % of d at full scale and
  // 1.1 % at half scale (d ≈ 22 px).
  void syntheticPlaneDepth_data() {
    QTest::addColumn<double>("scale");
    QTest::newRow("full") << 1.0;
    QTest::newRow("half") << 0.5;
  }
  void syntheticPlaneDepth() {
    QFETCH(double, scale);
    const cv::Mat tex = randomTexture();
    const cv::Mat left = mosaicBggr(renderView(tex, 0.0));
    const cv::Mat right = mosaicBggr(renderView(tex, kB));
    TextureOptions o;
    o.stereoScale = scale;
    o.stereoNumDisparities = scale == 1.0 ? 64 : 32;
    const RectifiedStereo s = StereoProcessor(syntheticCalibration(), o).compute(left, right);
    QCOMPARE(s.disparity.cols, static_cast<int>(std::lround(kW * scale)));
    QVERIFY(std::abs(s.baseline - kB) < 1e-9);
    QVERIFY(std::abs(s.focal - kF * scale) < 1e-9);
    // Matchable area: right of the search range, inside a small border.
    const int c0 = o.stereoNumDisparities + 8, r0 = 8, r1 = s.disparity.rows - 8;
    const int c1 = s.disparity.cols - 8;
    std::vector<double> rel;
    for (int v = r0; v < r1; ++v) {
      for (int u = c0; u < c1; ++u) {
        const float d = s.disparity.at<float>(v, u);
        if (!(d > 0.0F)) continue;
        const double z = s.focal * s.baseline / d;
        const double truth = planeDepth((v + 0.5) / scale - 0.5);
        rel.push_back(std::abs(z - truth) / truth);
      }
    }
    const double valid = static_cast<double>(rel.size()) / ((r1 - r0) * (c1 - c0));
    const double median = quantile(rel, 0.5), p95 = quantile(rel, 0.95);
    qInfo("synthetic plane, scale %.1f: valid %.3f, median rel. error %.4f, 95th %.4f", scale,
          valid, median, p95);
    QVERIFY2(valid > 0.90, qPrintable(QString("valid fraction %1").arg(valid)));
    QVERIFY2(median < 0.015, qPrintable(QString("median relative depth error %1").arg(median)));
    QVERIFY2(p95 < 0.04, qPrintable(QString("95th percentile relative error %1").arg(p95)));
  }

  // (c) The KAIST sample pair. Road region: the lower quarter of the rectified image,
  // right of the matcher's search range (the leftmost numDisparities columns cannot
  // match), inside the rectified image content. The car's body frame has its origin on
  // the ground (Vehicle2Stereo puts the camera 1.58 m above it), so the calibration implies
  // the road plane z = 0. The plane is fitted to all road points (total least squares),
  // then refitted to the points within 0.2 m of it (SGBM mismatches on the lane markings).
  // Measured (OpenCV 4.6, SGBM 3-way): valid 0.972, inliers 0.983, residual 0.041 m,
  // tilt 0.69°, offset 0.055 m (mean road z −0.026 m). Bounds: valid 0.8, inliers 0.85,
  // residual 0.06 m (a ¼ px disparity error at the region's far edge, 9.5 m, moves a point
  // 0.25·z²/(f·b) ≈ 0.11 m along the ray, 0.02 m in height; 1 px mismatches on bare asphalt
  // 0.07 m), tilt 2°, offset 0.1 m.
  void kaistSampleRoad() {
    PFSLAM_DATA_FILE(leftPath, "kaist_car/stereo_sample/image_left.png");
    PFSLAM_DATA_FILE(rightPath, "kaist_car/stereo_sample/image_right.png");
    PFSLAM_DATA_FILE(paramDir, "kaist_car/param/left_camera.yaml");
    const RobotModel robot = readKaistCalibration(paramDir.parent_path());  // io's loader
    QVERIFY(robot.stereo && robot.stereoToBody);
    const cv::Mat left = cv::imread(leftPath.string(), cv::IMREAD_UNCHANGED);
    const cv::Mat right = cv::imread(rightPath.string(), cv::IMREAD_UNCHANGED);
    QCOMPARE(left.type(), CV_8UC1);
    TextureOptions o;  // defaults: SGBM, half scale, 64 disparities, block 5
    const RectifiedStereo s = StereoProcessor(*robot.stereo, o).compute(left, right);
    const int rows = s.disparity.rows, cols = s.disparity.cols;
    cv::Mat region(s.disparity.size(), CV_8UC1, cv::Scalar(0));
    region(cv::Range(rows * 3 / 4, rows), cv::Range(o.stereoNumDisparities, cols)).setTo(255);
    region &= s.content;
    QVERIFY(cv::countNonZero(region) > 0.2 * rows * cols / 4);
    const double valid = validFraction(s.disparity, region);
    // Road points only: the disparity outside the region is cleared.
    RectifiedStereo road = s;
    road.disparity = cv::Mat(s.disparity.size(), CV_32F, cv::Scalar(0));  // new buffer
    s.disparity.copyTo(road.disparity, region);
    TextureOptions all = o;
    all.pixelStride = 1;
    all.maxDepth = 40.0;
    const ColouredPoints pts = stereoBodyPoints(road, *robot.stereoToBody, all);
    QVERIFY(pts.points.size() > 1000);
    const std::vector<Eigen::Vector3f> kept = inliers(pts.points, fitPlane(pts.points), 0.2);
    const PlaneFit fit = fitPlane(kept);
    const double inlierFraction = static_cast<double>(kept.size()) / pts.points.size();
    const double tiltDeg = std::acos(fit.normal.z()) * 180.0 / M_PI;
    qInfo(
        "KAIST road: valid %.3f, %zu points, inliers %.3f, plane residual %.3f m, tilt %.2f deg, "
        "offset %.3f m",
        valid, pts.points.size(), inlierFraction, fit.rms, tiltDeg, fit.offset);
    QVERIFY2(valid > 0.80, qPrintable(QString("road valid fraction %1").arg(valid)));
    QVERIFY2(inlierFraction > 0.85, qPrintable(QString("inlier fraction %1").arg(inlierFraction)));
    QVERIFY2(fit.rms < 0.06, qPrintable(QString("plane residual %1 m").arg(fit.rms)));
    QVERIFY2(tiltDeg < 2.0, qPrintable(QString("plane tilt %1 deg").arg(tiltDeg)));
    QVERIFY2(std::abs(fit.offset) < 0.1, qPrintable(QString("plane offset %1 m").arg(fit.offset)));
  }
};

QTEST_GUILESS_MAIN(TestStereoDepth)
#include "test_stereo_depth.moc"
