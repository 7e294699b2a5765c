// The dataset cache (io/dataset_cache.h): every field of a Dataset comes back bit for
// bit, a time window reads what applyLoadOptions keeps (and no image of a dropped
// frame), the registry opens a cache, and a truncated or foreign file is refused with
// the file named.
#include <QtTest>

#include <cmath>
#include <fstream>

#include "common/error.h"
#include "io/dataset_cache.h"
#include "io/load_options.h"
#include "datasets/open_dataset.h"
#include "support/temp_dir.h"

using namespace pfslam;

namespace {

cv::Mat pattern(int rows, int cols, int type, int salt) {
  cv::Mat m(rows, cols, type);
  for (std::size_t i = 0; i < m.total() * m.elemSize(); ++i)
    m.data[i] = static_cast<uchar>((i * 31 + static_cast<std::size_t>(salt)) % 251);
  return m;
}

bool sameMat(const cv::Mat& a, const cv::Mat& b) {
  if (a.rows != b.rows || a.cols != b.cols || a.type() != b.type()) return false;
  return a.empty() || std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// A dataset with every stream, optional and image filled with values that are not round.
Dataset everything() {
  Dataset d;
  d.name = "cache-test";
  d.format = "sim";
  d.sourcePath = "sim:seed=7";
  d.robot.name = "robot";
  d.robot.motionSource = MotionSource::WheelsAndGyro;
  d.robot.metresPerTickLeft = 0.0022 / 3.0;
  d.robot.metresPerTickRight = 0.0022 / 7.0;
  d.robot.trackWidth = 0.311;
  d.robot.lidarToBody.translate(Eigen::Vector3d(0.1, -0.2, 0.3))
      .rotate(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));
  d.robot.bodyHeight = 0.93;
  d.robot.depthCameraToBody =
      Eigen::Isometry3d(Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitY()));
  d.robot.depthIntrinsics = PinholeIntrinsics{585.05, 585.05, 242.94, 315.84, 640, 480};
  StereoCalibration stereo;
  stereo.leftK = pattern(3, 3, CV_64F, 1);
  stereo.rightP = pattern(3, 4, CV_64F, 2);
  stereo.width = 1280, stereo.height = 560, stereo.baseline = 0.475;
  d.robot.stereo = stereo;
  for (int i = 0; i < 30; ++i) {
    const double t = 100.0 + i / 10.0 + 1e-9 * i;
    Scan s;
    s.t = t + 0.011;
    s.angleMin = -2.356F, s.angleIncrement = 0.0043633F, s.rangeMin = 0.1F, s.rangeMax = 30.0F;
    for (int b = 0; b < 50; ++b) s.ranges.push_back(1.0F / float(b + i + 1));
    s.ranges[3] = std::numeric_limits<float>::quiet_NaN();
    if (i % 2) s.odometry = Pose2{i / 3.0, -i / 7.0, i / 11.0};
    if (i % 3) s.head = HeadAngles{i / 13.0, -i / 17.0};
    d.scans.push_back(s);
    d.wheelTicks.push_back({t, i / 3.0, i / 9.0});
    ImuSample imu;
    imu.t = t + 0.003;
    imu.angularVelocity = {0.1 / (i + 1), 0.2, std::sqrt(double(i))};
    imu.linearAcceleration = {9.81 / 3.0, -1.0 / 3.0, i / 7.0};
    d.imu.push_back(imu);
    d.fog.push_back({t, Eigen::Vector3d(1e-5 * i, 2e-5, 3e-5 / (i + 1))});
    d.odometry.push_back({t, Pose2{i / 5.0, i / 6.0, i / 8.0}, 0.3, -0.1});
    d.joints.push_back({t, HeadAngles{0.01 * i, -0.02 * i}});
  }
  for (int k = 0; k < 3; ++k) {
    RgbdFrame f;
    f.t = 100.05 + k;
    f.rgbTime = f.t + 0.012;
    f.disparity = pattern(48, 64, CV_16UC1, k);
    f.rgb = pattern(48, 64, CV_8UC3, 10 + k);
    d.rgbd.push_back(f);
  }
  StereoFrame sf;
  sf.t = 101.0;
  sf.leftPath = "/data/left/0001.png";
  sf.rightPath = "/data/right/0001.png";
  d.stereo.push_back(sf);
  GroundTruth gt;
  for (int i = 0; i < 40; ++i) gt.poses.push_back({100.0 + i / 13.0, Pose2{i / 3.0, 0.5, -0.25}});
  gt.occupancy = pattern(20, 30, CV_8UC1, 3);
  gt.floorColour = pattern(20, 30, CV_8UC3, 4);
  gt.originX = -12.3456789, gt.originY = 4.5, gt.resolution = 0.05;
  d.groundTruth = gt;
  d.metadata["sim.seed"] = "7";
  d.metadata["laser.fov_deg"] = "270";
  return d;
}

template <class R, class F>
void compareRecords(const std::vector<R>& a, const std::vector<R>& b, F same) {
  QCOMPARE(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) QVERIFY2(same(a[i], b[i]), "a record differs");
}

bool samePose(const Pose2& a, const Pose2& b) {
  return sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.theta, b.theta);
}

void compareDatasets(const Dataset& a, const Dataset& b) {
  QCOMPARE(b.name, a.name);
  QCOMPARE(b.format, a.format);
  QCOMPARE(b.sourcePath, a.sourcePath);
  QCOMPARE(b.robot.name, a.robot.name);
  QVERIFY(b.robot.motionSource == a.robot.motionSource);
  QVERIFY(sameBits(b.robot.metresPerTickLeft, a.robot.metresPerTickLeft));
  QVERIFY(sameBits(b.robot.trackWidth, a.robot.trackWidth));
  QVERIFY(b.robot.lidarToBody.matrix() == a.robot.lidarToBody.matrix());
  QCOMPARE(b.robot.depthCameraToBody.has_value(), a.robot.depthCameraToBody.has_value());
  if (a.robot.depthCameraToBody)
    QVERIFY(b.robot.depthCameraToBody->matrix() == a.robot.depthCameraToBody->matrix());
  QCOMPARE(b.robot.depthIntrinsics.has_value(), a.robot.depthIntrinsics.has_value());
  if (a.robot.depthIntrinsics) QCOMPARE(b.robot.depthIntrinsics->cy, a.robot.depthIntrinsics->cy);
  QCOMPARE(b.robot.stereo.has_value(), a.robot.stereo.has_value());
  if (a.robot.stereo) {
    QVERIFY(sameMat(b.robot.stereo->leftK, a.robot.stereo->leftK));
    QVERIFY(sameMat(b.robot.stereo->rightP, a.robot.stereo->rightP));
    QVERIFY(b.robot.stereo->leftD.empty());
    QCOMPARE(b.robot.stereo->baseline, a.robot.stereo->baseline);
  }
  compareRecords(a.scans, b.scans, [](const Scan& x, const Scan& y) {
    return sameBits(x.t, y.t) && x.angleIncrement == y.angleIncrement && x.rangeMax == y.rangeMax &&
           x.ranges.size() == y.ranges.size() &&
           std::memcmp(x.ranges.data(), y.ranges.data(), 4 * x.ranges.size()) == 0 &&
           x.odometry.has_value() == y.odometry.has_value() &&
           (!x.odometry || samePose(*x.odometry, *y.odometry)) &&
           x.head.has_value() == y.head.has_value() &&
           (!x.head || sameBits(x.head->headPitch, y.head->headPitch));
  });
  compareRecords(a.wheelTicks, b.wheelTicks, [](const WheelTicks& x, const WheelTicks& y) {
    return sameBits(x.t, y.t) && sameBits(x.left, y.left) && sameBits(x.right, y.right);
  });
  compareRecords(a.imu, b.imu, [](const ImuSample& x, const ImuSample& y) {
    return sameBits(x.t, y.t) && x.angularVelocity == y.angularVelocity &&
           x.linearAcceleration == y.linearAcceleration;
  });
  compareRecords(a.fog, b.fog, [](const FogSample& x, const FogSample& y) {
    return sameBits(x.t, y.t) && x.delta == y.delta;
  });
  compareRecords(a.odometry, b.odometry, [](const OdometryPose& x, const OdometryPose& y) {
    return sameBits(x.t, y.t) && samePose(x.pose, y.pose) && x.tv == y.tv && x.rv == y.rv;
  });
  compareRecords(a.joints, b.joints, [](const JointSample& x, const JointSample& y) {
    return sameBits(x.t, y.t) && x.angles.neckYaw == y.angles.neckYaw;
  });
  compareRecords(a.rgbd, b.rgbd, [](const RgbdFrame& x, const RgbdFrame& y) {
    return sameBits(x.t, y.t) && sameBits(x.rgbTime, y.rgbTime) &&
           sameMat(x.disparity, y.disparity) && sameMat(x.rgb, y.rgb) && x.rgbPath == y.rgbPath;
  });
  compareRecords(a.stereo, b.stereo, [](const StereoFrame& x, const StereoFrame& y) {
    return x.t == y.t && x.leftPath == y.leftPath && x.rightPath == y.rightPath &&
           x.left.empty() == y.left.empty();
  });
  QCOMPARE(b.groundTruth.has_value(), a.groundTruth.has_value());
  if (a.groundTruth) {
    compareRecords(a.groundTruth->poses, b.groundTruth->poses,
                   [](const TimedPose& x, const TimedPose& y) {
                     return sameBits(x.t, y.t) && samePose(x.pose, y.pose);
                   });
    QVERIFY(sameMat(b.groundTruth->occupancy, a.groundTruth->occupancy));
    QVERIFY(sameMat(b.groundTruth->floorColour, a.groundTruth->floorColour));
    QVERIFY(sameBits(b.groundTruth->originX, a.groundTruth->originX));
  }
  QVERIFY(b.metadata == a.metadata);
}

}  // namespace

class TestDatasetCache : public QObject {
  Q_OBJECT
 private slots:
  void everyFieldComesBackBitForBit() {
    test::TempDir dir;
    const Dataset d = everything();
    const auto file = dir / "d.pfds";
    writeDatasetCache(d, file);
    QVERIFY(isDatasetCache(file));
    QVERIFY(isCurrentDatasetCache(file));
    compareDatasets(d, readDatasetCache(file));
    // Through the registry, as `pfslam run FILE.pfds` opens it: the original format.
    const Dataset opened = openDataset(file.string());
    QCOMPARE(DatasetCacheLoader().canRead(file.string()), 100);
    QCOMPARE(DatasetCacheLoader().canRead((dir / "missing.pfds").string()), 0);
    QCOMPARE(opened.format, std::string("sim"));
    compareDatasets(d, opened);
  }

  void aTimeWindowKeepsWhatTheLoaderOptionsKeep() {
    test::TempDir dir;
    const Dataset d = everything();
    writeDatasetCache(d, dir / "d.pfds");
    LoadOptions o;
    o.timeBegin = 0.9;  // relative to the first stamp (100.0)
    o.timeEnd = 2.0;
    o.beamDecimation = 2;
    Dataset expected = d;
    applyLoadOptions(expected, o);
    const Dataset read = readDatasetCache(dir / "d.pfds", o);
    compareDatasets(expected, read);
    QCOMPARE(read.rgbd.size(), std::size_t(1));  // the frame at 101.05 only, with images
    QVERIFY(!read.rgbd[0].rgb.empty());
    QCOMPARE(read.scans.front().ranges.size(), std::size_t(25));
  }

  void aForeignOrTruncatedFileIsRefusedNamingIt() {
    test::TempDir dir;
    const auto file = dir / "d.pfds";
    writeDatasetCache(everything(), file);
    const auto size = std::filesystem::file_size(file);
    for (const auto cut : {size - 1, size / 2, std::uintmax_t(20)}) {
      std::filesystem::copy_file(file, dir / "cut.pfds",
                                 std::filesystem::copy_options::overwrite_existing);
      std::filesystem::resize_file(dir / "cut.pfds", cut);
      try {
        readDatasetCache(dir / "cut.pfds");
        QFAIL("a truncated cache was read");
      } catch (const DataError& e) {
        const std::string what = e.what();
        QVERIFY2(what.find("cut.pfds") != std::string::npos, e.what());
        QVERIFY2(what.find("truncated") != std::string::npos ||
                     what.find("implausible") != std::string::npos ||
                     what.find("bad image") != std::string::npos,
                 e.what());
      }
    }
    {  // a cache of another format version: recognised, refused naming the version
      std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(8);
      const std::uint32_t old = 1;
      f.write(reinterpret_cast<const char*>(&old), sizeof old);
    }
    QVERIFY(isDatasetCache(file) && !isCurrentDatasetCache(file));
    try {
      readDatasetCache(file);
      QFAIL("a cache of version 1 was read");
    } catch (const DataError& e) {
      QVERIFY2(std::string(e.what()).find("format version 1") != std::string::npos, e.what());
    }
    std::ofstream(dir / "other.pfds") << "PFSLAMDX and more bytes";
    QVERIFY(!isDatasetCache(dir / "other.pfds"));
    QVERIFY_THROWS_EXCEPTION(DataError, readDatasetCache(dir / "other.pfds"));
    QVERIFY(!isDatasetCache(dir / "missing.pfds"));
  }
};

QTEST_GUILESS_MAIN(TestDatasetCache)
#include "test_dataset_cache.moc"
