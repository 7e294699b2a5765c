// ECE276A loader: the real run 20 (encoders, IMU, Kinect stamps; Hokuyo and images
// absent), a written complete folder with exact values, and bad input.
#include <QtTest>

#include <cstdint>
#include <cstring>
#include <numbers>

#include <opencv2/imgcodecs.hpp>

#include "datasets/open_dataset.h"
#include "io/ece276a_loader.h"
#include "io_test_util.h"
#include "npz_test_writer.h"
#include "support/temp_dir.h"
#include "support/test_data.h"

using namespace pfslam;
using namespace pfslam::test;

namespace {

constexpr std::size_t kBeams = 1081;

// A Hokuyo file with N scans: beam b of scan k = 1 + 0.001·b + k (metres).
std::map<std::string, std::string> hokuyoMembers(std::size_t n,
                                                 std::vector<float>* rangesOut = nullptr) {
  std::vector<float> r(kBeams * n);
  for (std::size_t b = 0; b < kBeams; ++b) {
    for (std::size_t k = 0; k < n; ++k) r[b * n + k] = 1.0F + 0.001F * b + k;
  }
  if (rangesOut) *rangesOut = r;
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = 1000.0 + 0.025 * k;
  const double pi = std::numbers::pi;
  return {{"angle_min", npyScalar(-0.75 * pi)},
          {"angle_max", npyScalar(0.75 * pi)},
          {"angle_increment", npyScalar(1.5 * pi / 1080)},
          {"range_min", npyScalar(0.1)},
          {"range_max", npyScalar(30.0)},
          {"ranges", npy<float>("<f4", {kBeams, n}, r)},
          {"time_stamps", npy<double>("<f8", {n}, t)}};
}

void writeFullFolder(const std::filesystem::path& dir) {
  // Encoders (4, 3) Fortran int16: rows FR FL RR RL; column k stored contiguously.
  // Columns: [FR FL RR RL] = [1 2 3 4], [5 6 7 8], [10 20 30 40].
  writeNpz(
      dir / "Encoders7.npz",
      {{"counts", npy<std::int16_t>("<i2", {4, 3}, {1, 2, 3, 4, 5, 6, 7, 8, 10, 20, 30, 40}, true)},
       {"time_stamps", npy<double>("<f8", {3}, {1000.0, 1000.025, 1000.05})}});
  writeNpz(dir / "Imu7.npz",
           {{"angular_velocity", npy<double>("<f8", {3, 2}, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6})},
            {"linear_acceleration", npy<double>("<f8", {3, 2}, {0, 0, 0, 0, 1, 1})},
            {"time_stamps", npy<double>("<f8", {2}, {1000.0, 1000.01})}});
  writeNpz(dir / "Hokuyo7.npz", hokuyoMembers(2));
  writeNpz(dir / "Kinect7.npz",
           {{"disparity_time_stamps", npy<double>("<f8", {2}, {1000.01, 1000.04})},
            {"rgb_time_stamps", npy<double>("<f8", {3}, {1000.0, 1000.03, 1000.05})}});
  const cv::Mat disparity(480, 640, CV_16UC1, cv::Scalar(700));
  const cv::Mat rgb(480, 640, CV_8UC3, cv::Scalar(10, 20, 30));
  std::filesystem::create_directories(dir / "dataRGBD/Disparity7");
  std::filesystem::create_directories(dir / "dataRGBD/RGB7");
  for (int k = 1; k <= 2; ++k) {
    cv::imwrite((dir / ("dataRGBD/Disparity7/disparity7_" + std::to_string(k) + ".png")).string(),
                disparity);
  }
  for (int k = 1; k <= 3; ++k) {
    cv::imwrite((dir / ("dataRGBD/RGB7/rgb7_" + std::to_string(k) + ".png")).string(), rgb);
  }
}

Dataset load(const std::filesystem::path& p) {
  return Ece276aLoader().load(p.string(), {}, {}, {});
}

}  // namespace

class TestEce276aLoader : public QObject {
  Q_OBJECT
 private slots:
  void realRun20() {
    PFSLAM_DATA_FILE(dir, "ucsd_pr2");
    const Dataset d = openDataset(dir.string());
    QCOMPARE(d.format, std::string("ece276a"));
    QCOMPARE(d.name, std::string("ucsd-20"));
    QCOMPARE(d.wheelTicks.size(), std::size_t(4956));
    QCOMPARE(d.imu.size(), std::size_t(12187));
    const double imuRate = (d.imu.size() - 1) / (d.imu.back().t - d.imu.front().t);
    QVERIFY2(std::abs(imuRate - 100.0) < 3.0, qPrintable(QString::number(imuRate)));
    QVERIFY(d.scans.empty());
    QCOMPARE(d.metadata.at("ece276a.disparity_stamps"), std::string("2407"));
    QCOMPARE(d.metadata.at("ece276a.rgb_stamps"), std::string("2289"));
    QCOMPARE(d.metadata.at("missing_streams"), std::string("lidar,rgbd_images"));
    QCOMPARE(int(d.robot.motionSource), int(MotionSource::WheelsAndGyro));
    QCOMPARE(d.robot.metresPerTickLeft, 0.0022);
    QCOMPARE(d.robot.trackWidth, 0.3937);
    // The robot stands still at first: gravity along +z, about 1 g.
    QVERIFY(std::abs(d.imu.front().linearAcceleration.norm() - 9.81) < 0.5);
  }
  void writtenFolderExactValues() {
    TempDir tmp;
    writeFullFolder(tmp.path());
    const Dataset d = openDataset(tmp.path().string());
    QCOMPARE(d.name, std::string("ucsd-7"));
    QCOMPARE(d.wheelTicks.size(), std::size_t(3));
    QCOMPARE(d.wheelTicks[1].left, 7.0);   // (FL 6 + RL 8)/2
    QCOMPARE(d.wheelTicks[1].right, 6.0);  // (FR 5 + RR 7)/2
    QCOMPARE(d.wheelTicks[2].left, 30.0);
    QCOMPARE(d.wheelTicks[2].t, 1000.05);
    QCOMPARE(d.imu.size(), std::size_t(2));
    QCOMPARE(d.imu[1].angularVelocity, Eigen::Vector3d(0.2, 0.4, 0.6));
    QCOMPARE(d.imu[1].linearAcceleration.z(), Ece276aLoader::kGravity);
    QCOMPARE(d.scans.size(), std::size_t(2));
    const Scan& s = d.scans[1];
    QCOMPARE(s.ranges.size(), kBeams);
    QCOMPARE(s.ranges[500], 1.0F + 0.001F * 500 + 1);
    QVERIFY(std::abs(s.angleMin + 0.75 * std::numbers::pi) < 1e-6);
    QVERIFY(std::abs(s.angle(1080) - 0.75 * std::numbers::pi) < 1e-4);
    QCOMPARE(s.rangeMax, 30.0F);
    QCOMPARE(d.rgbd.size(), std::size_t(2));
    QCOMPARE(d.rgbd[0].rgbTime, 1000.0);   // 1000.01: nearest RGB 1000.0
    QCOMPARE(d.rgbd[1].rgbTime, 1000.03);  // 1000.04: tie 1000.03/1000.05 → earlier
    QVERIFY(d.rgbd[1].rgbPath.ends_with("dataRGBD/RGB7/rgb7_2.png"));
    QVERIFY(d.rgbd[1].disparityPath.ends_with("dataRGBD/Disparity7/disparity7_2.png"));
    QVERIFY(d.rgbd[0].disparity.empty());  // lazy: paths only
    QCOMPARE(d.metadata.at("missing_streams"), std::string());
    QCOMPARE(d.robot.lidarToBody.translation().x(), 0.1509);
    // Depth camera optical z axis looks forward and down (pitch 0.36 rad).
    const Eigen::Vector3d z = d.robot.depthCameraToBody->linear().col(2);
    QVERIFY(std::abs(z.z() + std::sin(0.36)) < 1e-9 && z.x() > 0.9);
    QCOMPARE(d.robot.depthIntrinsics->fx, 585.05);
    // The README's K lists (row, column); cx is the column coordinate (texture, sim).
    QCOMPARE(d.robot.depthIntrinsics->cx, 315.84);
    QCOMPARE(d.robot.depthIntrinsics->cy, 242.94);
    QCOMPARE(d.robot.depthIntrinsics->width, 640);
    // A single file of the folder selects the same dataset.
    QCOMPARE(openDataset((tmp / "Imu7.npz").string()).wheelTicks.size(), std::size_t(3));
  }
  // Ranges stored as NumPy writes them (float32, C order, read in place) or as float64,
  // Fortran order or big-endian float32 give the same scans.
  void rangesInAnyLayout() {
    std::vector<float> r;
    auto m = hokuyoMembers(3, &r);
    const std::size_t n = 3;
    std::vector<double> r8(r.begin(), r.end());
    std::vector<float> fortran(r.size());
    std::string bigEndian(r.size() * 4, '\0');
    for (std::size_t b = 0; b < kBeams; ++b) {
      for (std::size_t k = 0; k < n; ++k) {
        fortran[k * kBeams + b] = r[b * n + k];
        char bytes[4];
        std::memcpy(bytes, &r[b * n + k], 4);
        for (int i = 0; i < 4; ++i) bigEndian[(b * n + k) * 4 + i] = bytes[3 - i];
      }
    }
    TempDir tmp;
    writeNpz(tmp / "Hokuyo1.npz", m);
    const Dataset base = load(tmp.path());
    QCOMPARE(base.scans.size(), n);
    QCOMPARE(base.scans[2].ranges[1000], r[1000 * n + 2]);
    for (const std::string& variant :
         {npy<double>("<f8", {kBeams, n}, r8), npy<float>("<f4", {kBeams, n}, fortran, true),
          npyBytes(">f4", {kBeams, n}, bigEndian)}) {
      m["ranges"] = variant;
      writeNpz(tmp / "Hokuyo1.npz", m);
      const Dataset d = load(tmp.path());
      QCOMPARE(d.scans.size(), n);
      for (std::size_t k = 0; k < n; ++k) QVERIFY(d.scans[k].ranges == base.scans[k].ranges);
    }
  }
  void rangesPolicy() {
    TempDir tmp;
    auto m = hokuyoMembers(1);
    std::vector<float> r(kBeams, 2.0F);
    r[0] = std::numeric_limits<float>::quiet_NaN();
    r[1] = std::numeric_limits<float>::infinity();
    r[2] = 0.05F;  // below range_min
    m["ranges"] = npy<float>("<f4", {kBeams, 1}, r);
    writeNpz(tmp / "Hokuyo3.npz", m);
    const Dataset d = load(tmp.path());
    QCOMPARE(d.scans.size(), std::size_t(1));
    QVERIFY(!d.scans[0].valid(0) && !d.scans[0].valid(1) && !d.scans[0].valid(2));
    QVERIFY(d.scans[0].valid(3));
    QCOMPARE(d.metadata.at("missing_streams"), std::string("encoders,imu,kinect"));
    r[7] = -1.0F;
    m["ranges"] = npy<float>("<f4", {kBeams, 1}, r);
    writeNpz(tmp / "Hokuyo3.npz", m);
    PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "Hokuyo3.npz", "'ranges'", "(7, 0)", "negative");
  }
  void badArrays() {
    TempDir tmp;
    const auto enc = [&](const std::string& counts, const std::string& stamps) {
      writeNpz(tmp / "Encoders5.npz", {{"counts", counts}, {"time_stamps", stamps}});
      return tmp.path();
    };
    const std::string t3 = npy<double>("<f8", {3}, {1.0, 2.0, 3.0});
    const std::vector<std::int16_t> c12(12, 1);
    PFSLAM_EXPECT_DATA_ERROR(load(enc(npy<double>("<f8", {4, 3}, std::vector<double>(12)), t3)),
                             "Encoders5.npz", "'counts'", "expected dtype int16");
    PFSLAM_EXPECT_DATA_ERROR(load(enc(npy<std::int16_t>("<i2", {3, 4}, c12), t3)), "'counts'",
                             "expected shape (4, N)", "(3, 4)");
    PFSLAM_EXPECT_DATA_ERROR(
        load(enc(npy<std::int16_t>("<i2", {4, 3}, c12), npy<double>("<f8", {2}, {1.0, 2.0}))),
        "'time_stamps'", "expected shape (3,)");
    PFSLAM_EXPECT_DATA_ERROR(
        load(enc(npy<std::int16_t>("<i2", {4, 3}, c12), npy<double>("<f8", {3}, {1.0, 3.0, 2.0}))),
        "'time_stamps'", "time stamp 2", "non-decreasing");
    PFSLAM_EXPECT_DATA_ERROR(
        load(enc(npy<std::int16_t>("<i2", {4, 3}, c12), npy<double>("<f8", {3}, {1.0, NAN, 2.0}))),
        "'time_stamps'", "time stamp 1", "not finite");
    std::filesystem::remove(tmp / "Encoders5.npz");
    writeNpz(tmp / "Imu5.npz",
             {{"angular_velocity", npy<double>("<f8", {3, 1}, {0.0, NAN, 0.0})},
              {"linear_acceleration", npy<double>("<f8", {3, 1}, {0.0, 0.0, 1.0})},
              {"time_stamps", npy<double>("<f8", {1}, {1.0})}});
    PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "Imu5.npz", "'angular_velocity'", "(1, 0)",
                             "not finite");
    writeNpz(tmp / "Imu5.npz", {{"angular_velocity", npy<double>("<f8", {3, 1}, {0.0, 0.0, 0.0})}});
    PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "Imu5.npz", "'linear_acceleration'",
                             "not in the archive");
  }
  void truncatedAndMissing() {
    TempDir tmp;
    writeFullFolder(tmp.path());
    const std::string bytes = readBytes(tmp / "Imu7.npz");
    for (std::size_t cut : {std::size_t(10), bytes.size() / 2, bytes.size() - 10}) {
      writeText(tmp / "Imu7.npz", bytes.substr(0, cut));
      PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "Imu7.npz");
    }
    TempDir empty;
    const std::string emptyDir = empty.path().string();
    PFSLAM_EXPECT_DATA_ERROR(load(empty.path()), emptyDir.c_str(), "no EncodersNN.npz");
    PFSLAM_EXPECT_DATA_ERROR(openDataset(empty.path().string()), "no loader");
    writeNpz(empty / "Imu8.npz", {{"x", npyScalar(1.0)}});
    writeNpz(empty / "Imu9.npz", {{"x", npyScalar(1.0)}});
    PFSLAM_EXPECT_DATA_ERROR(load(empty.path()), "several datasets", "Encoders8.npz");
  }
};

QTEST_GUILESS_MAIN(TestEce276aLoader)
#include "test_ece276a_loader.moc"
