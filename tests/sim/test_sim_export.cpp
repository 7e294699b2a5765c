// `pfslam sim --out DIR` and the ECE276A folder it writes: loading it back with the
// ECE276A loader (openDataset) gives the records, calibration, texture map and ground
// truth of the simulation.
#include <QProcess>
#include <QtTest>

#include <cmath>
#include <cstring>

#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "datasets/open_dataset.h"
#include "io/npz_reader.h"
#include "sim/demo_dataset.h"
#include "sim/ece276a_writer.h"
#include "support/temp_dir.h"
#include "texture/texture_mapper.h"

using namespace pfslam;
using namespace pfslam::sim;

namespace {

QString cliPath() {
  return qEnvironmentVariable("PFSLAM_BINARY_DIR") + "/app/pfslam";
}

int runCli(const QStringList& args, QString* errors = nullptr) {
  QProcess p;
  p.start(cliPath(), args);
  if (!p.waitForFinished(110000)) return -1;
  if (errors) *errors = QString::fromUtf8(p.readAllStandardError());
  return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

SimOptions cliOptions(std::uint64_t seed, double duration, double rgbdRate) {
  SimOptions o = demoOptions(seed);
  o.path.duration = duration;
  o.sensors.rgbdRate = rgbdRate;
  return o;
}

bool sameImages(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

// The true pose nearest in time to `t`.
Pose2 nearestPose(const std::vector<TimedPose>& poses, double t) {
  const auto it = std::lower_bound(poses.begin(), poses.end(), t,
                                   [](const TimedPose& p, double x) { return p.t < x; });
  if (it == poses.end()) return poses.back().pose;
  if (it != poses.begin() && t - (it - 1)->t < it->t - t) return (it - 1)->pose;
  return it->pose;
}

// The texture map of `frames` seen from the true poses, with `robot`'s Kinect model.
std::shared_ptr<const TextureImage> textureOf(const RobotModel& robot,
                                              const std::vector<RgbdFrame>& frames,
                                              const GroundTruth& gt) {
  TextureOptions o;
  o.resolution = gt.resolution;
  TextureMapper mapper(o, robot);
  for (const RgbdFrame& f : frames) mapper.integrateRgbd(f, nearestPose(gt.poses, f.t));
  return mapper.image();
}

bool sameTexture(const TextureImage& a, const TextureImage& b) {
  return a.originX == b.originX && a.originY == b.originY && a.resolution == b.resolution &&
         sameImages(a.colour, b.colour) && sameImages(a.observed, b.observed);
}

}  // namespace

class TestSimExport : public QObject {
  Q_OBJECT

 private slots:
  void cliRoundTrip() {
    test::TempDir dir;
    const std::filesystem::path out = dir / "sim3";
    QString errors;
    const int rc = runCli({"sim", "--out", QString::fromStdString(out.string()), "--seed", "3",
                           "--duration", "15", "--rgbd-rate", "1", "--quiet"},
                          &errors);
    QVERIFY2(rc == 0, qPrintable(errors));
    for (const char* f :
         {"Encoders20.npz", "Imu20.npz", "Hokuyo20.npz", "Kinect20.npz",
          "dataRGBD/RGB20/rgb20_1.png", "dataRGBD/Disparity20/disparity20_1.png", "groundtruth.tum",
          "groundtruth.json", "true_occupancy.png", "true_floor.png"}) {
      QVERIFY2(std::filesystem::exists(out / f), f);
    }
    const Simulation sim(cliOptions(3, 15.0, 1.0));
    const Dataset expected = sim.dataset();
    const Dataset loaded = openDataset(out.string());
    QCOMPARE(loaded.format, std::string("ece276a"));
    QCOMPARE(loaded.name, std::string("sim3"));  // the folder's name, not "ucsd-20"
    // Encoders: exact (integer counts, float64 stamps).
    QCOMPARE(loaded.wheelTicks.size(), expected.wheelTicks.size());
    for (std::size_t k = 0; k < expected.wheelTicks.size(); ++k) {
      QCOMPARE(loaded.wheelTicks[k].t, expected.wheelTicks[k].t);
      QCOMPARE(loaded.wheelTicks[k].left, expected.wheelTicks[k].left);
      QCOMPARE(loaded.wheelTicks[k].right, expected.wheelTicks[k].right);
    }
    // IMU: rates exact, accelerations through g within rounding.
    QCOMPARE(loaded.imu.size(), expected.imu.size());
    for (std::size_t k = 0; k < expected.imu.size(); ++k) {
      QCOMPARE(loaded.imu[k].t, expected.imu[k].t);
      QVERIFY(loaded.imu[k].angularVelocity == expected.imu[k].angularVelocity);
      QVERIFY((loaded.imu[k].linearAcceleration - expected.imu[k].linearAcceleration).norm() <
              1e-12);
    }
    // LiDAR: float32 ranges exact, geometry as written; dropouts stay invalid.
    QCOMPARE(loaded.scans.size(), expected.scans.size());
    for (std::size_t k = 0; k < expected.scans.size(); ++k) {
      const Scan& a = loaded.scans[k];
      const Scan& b = expected.scans[k];
      QCOMPARE(a.t, b.t);
      QVERIFY(a.ranges == b.ranges);
      QCOMPARE(a.ranges.size(), std::size_t{1081});
      QVERIFY(std::abs(a.angleMin - b.angleMin) < 1e-7F);
      QVERIFY(std::abs(a.angleIncrement - b.angleIncrement) < 1e-9F);
      QCOMPARE(a.validCount(), b.validCount());
    }
    // RGB-D: same stamps; the PNGs hold exactly the rendered images.
    QCOMPARE(loaded.rgbd.size(), expected.rgbd.size());
    QVERIFY(loaded.rgbd.size() >= 13);
    for (std::size_t k = 0; k < loaded.rgbd.size(); k += 4) {
      QCOMPARE(loaded.rgbd[k].t, expected.rgbd[k].t);
      QCOMPARE(loaded.rgbd[k].rgbTime, expected.rgbd[k].rgbTime);
      const RgbdImages im = sim.renderFrame(k, expected.rgbd[k].t);
      QVERIFY(
          sameImages(cv::imread(loaded.rgbd[k].disparityPath, cv::IMREAD_UNCHANGED), im.disparity));
      QVERIFY(sameImages(cv::imread(loaded.rgbd[k].rgbPath, cv::IMREAD_COLOR), im.rgb));
    }
    // Ground truth: poses to TUM precision, rasters exact.
    QVERIFY(loaded.groundTruth.has_value());
    const GroundTruth& g = *loaded.groundTruth;
    const GroundTruth& e = *expected.groundTruth;
    QCOMPARE(g.poses.size(), e.poses.size());
    for (std::size_t k = 0; k < e.poses.size(); k += 10) {
      QVERIFY(std::abs(g.poses[k].t - e.poses[k].t) < 1e-9);
      QVERIFY(std::abs(g.poses[k].pose.x - e.poses[k].pose.x) < 1e-9);
      QVERIFY(std::abs(g.poses[k].pose.y - e.poses[k].pose.y) < 1e-9);
      QVERIFY(std::abs(std::remainder(g.poses[k].pose.theta - e.poses[k].pose.theta, 2 * M_PI)) <
              1e-9);
    }
    QCOMPARE(g.originX, e.originX);
    QCOMPARE(g.originY, e.originY);
    QCOMPARE(g.resolution, e.resolution);
    QVERIFY(sameImages(g.occupancy, e.occupancy));
    QVERIFY(sameImages(g.floorColour, e.floorColour));
  }

  // The Kinect calibration survives the round trip through the files: the ECE276A loader
  // gives the simulator's intrinsics (cx = 315.84 is the column coordinate, cy = 242.94
  // the row, as core/texture reads them) and extrinsics, so the texture map of the
  // loaded folder equals the in-memory dataset's.
  void kinectCalibrationAndTextureRoundTrip() {
    test::TempDir dir;
    SimOptions options = cliOptions(5, 8.0, 1.0);
    options.renderImages = false;  // images rendered on demand, as `pfslam sim` does
    const Simulation sim(options);
    const Dataset expected = sim.dataset();
    writeEce276aFolder(expected, dir / "sim5", {20},
                       [&](std::size_t k, double t) { return sim.renderFrame(k, t); });
    const Dataset loaded = openDataset((dir / "sim5").string());
    QCOMPARE(loaded.format, std::string("ece276a"));

    const RobotModel& a = loaded.robot;
    const RobotModel& e = expected.robot;
    QVERIFY(a.depthIntrinsics && e.depthIntrinsics);
    QCOMPARE(a.depthIntrinsics->fx, e.depthIntrinsics->fx);
    QCOMPARE(a.depthIntrinsics->fy, e.depthIntrinsics->fy);
    QCOMPARE(a.depthIntrinsics->cx, e.depthIntrinsics->cx);
    QCOMPARE(a.depthIntrinsics->cy, e.depthIntrinsics->cy);
    QCOMPARE(a.depthIntrinsics->cx, 315.84);  // column (width 640)
    QCOMPARE(a.depthIntrinsics->cy, 242.94);  // row (height 480)
    QCOMPARE(a.depthIntrinsics->width, e.depthIntrinsics->width);
    QCOMPARE(a.depthIntrinsics->height, e.depthIntrinsics->height);
    QVERIFY(a.depthCameraToBody && e.depthCameraToBody);
    QVERIFY(a.depthCameraToBody->matrix().isApprox(e.depthCameraToBody->matrix(), 1e-12));
    QVERIFY(a.lidarToBody.matrix().isApprox(e.lidarToBody.matrix(), 1e-12));

    // Texture map of the first frames from the true poses: files + loaded calibration
    // against in-memory images + the simulator's calibration.
    QVERIFY(expected.groundTruth.has_value());
    const GroundTruth& gt = *expected.groundTruth;
    const std::size_t frames = std::min<std::size_t>(4, expected.rgbd.size());
    QVERIFY(frames >= 3 && loaded.rgbd.size() == expected.rgbd.size());
    std::vector<RgbdFrame> inMemory(expected.rgbd.begin(), expected.rgbd.begin() + frames);
    for (std::size_t k = 0; k < frames; ++k) {
      const RgbdImages im = sim.renderFrame(k, inMemory[k].t);
      inMemory[k].disparity = im.disparity;
      inMemory[k].rgb = im.rgb;
    }
    const std::vector<RgbdFrame> fromFiles(loaded.rgbd.begin(), loaded.rgbd.begin() + frames);
    const auto texMemory = textureOf(e, inMemory, gt);
    const auto texFiles = textureOf(a, fromFiles, gt);
    QVERIFY(texMemory && texFiles);
    QVERIFY(cv::countNonZero(texMemory->observed) > 1000);
    QVERIFY(sameTexture(*texFiles, *texMemory));
    // The comparison sees the convention: cx and cy swapped (the K matrix as printed)
    // give another texture map.
    RobotModel swapped = a;
    std::swap(swapped.depthIntrinsics->cx, swapped.depthIntrinsics->cy);
    QVERIFY(!sameTexture(*textureOf(swapped, fromFiles, gt), *texMemory));
  }

  // The counts array is int16 (4, n) in Fortran order, rows [FR, FL, RR, RL].
  void encoderFileLayout() {
    test::TempDir dir;
    Dataset d;
    d.wheelTicks = {{0.0, 1.5, -2.0}, {0.025, 0.0, 3.5}};
    writeEce276aFolder(d, dir.path(), {7});
    const NpzReader npz(dir / "Encoders7.npz");
    const NpyArray counts = npz.read("counts");
    QCOMPARE(counts.type(), NpyType::Int16);
    QVERIFY(counts.header().fortranOrder);
    QCOMPARE(counts.shape(), (std::vector<std::size_t>{4, 2}));
    // C order of (4, 2): FR0 FR1 FL0 FL1 RR0 RR1 RL0 RL1; per side (front + rear)/2.
    const std::vector<double> c = counts.toDouble();
    QCOMPARE(0.5 * (c[0] + c[4]), -2.0);
    QCOMPARE(0.5 * (c[2] + c[6]), 1.5);
    QCOMPARE(0.5 * (c[1] + c[5]), 3.5);
    QCOMPARE(0.5 * (c[3] + c[7]), 0.0);
    QVERIFY(!std::filesystem::exists(dir / "Imu7.npz"));  // no IMU samples, no file
  }

  void writerRejectsUnwritableTicks() {
    test::TempDir dir;
    Dataset d;
    d.wheelTicks = {{0.0, 0.3, 0.0}};  // not a mean of two integer counts
    QVERIFY_THROWS_EXCEPTION(DataError, writeEce276aFolder(d, dir.path(), {}));
    d.wheelTicks = {{0.0, 40000.0, 0.0}};  // beyond int16
    QVERIFY_THROWS_EXCEPTION(DataError, writeEce276aFolder(d, dir.path(), {}));
  }

  void cliRejectsBadArguments() {
    test::TempDir dir;
    const QString out = QString::fromStdString((dir / "x").string());
    QString errors;
    QCOMPARE(runCli({"sim", "--out", out, "--duration", "-3"}, &errors), 2);
    QVERIFY(errors.contains("--duration"));
    QCOMPARE(runCli({"sim"}), 2);  // --out is required
    QCOMPARE(runCli({"sim", "--out", out, "--rgbd-rate", "500"}, &errors), 2);
    QVERIFY(errors.contains("--rgbd-rate"));
    QCOMPARE(runCli({"sim", "--out", out, "--duration", "99999"}, &errors), 2);
    QVERIFY(errors.contains("duration"));
    QVERIFY(!std::filesystem::exists(dir / "x"));
  }
};

QTEST_GUILESS_MAIN(TestSimExport)
#include "test_sim_export.moc"
