// THOR loader: the real joint file, written lidar/joint .mat files (matio) with exact
// values, the head-angle join and odometry integration, and bad input.
#include <QtTest>

#include <matio.h>

#include <numbers>

#include "datasets/open_dataset.h"
#include "io/thor_loader.h"
#include "io_test_util.h"
#include "support/temp_dir.h"
#include "support/test_data.h"

using namespace pfslam;
using namespace pfslam::test;

namespace {

matvar_t* doubles(const char* name, std::size_t rows, std::size_t cols, std::vector<double> v) {
  std::size_t dims[2] = {rows, cols};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, v.data(), 0);  // copies
}

struct LidarElement {
  double t;
  std::vector<double> scan;
  std::vector<double> deltaPose;
};

std::vector<double> rampScan(double base) {
  std::vector<double> s(ThorLoader::kBeams);
  for (std::size_t b = 0; b < s.size(); ++b) s[b] = base + 0.01 * b;
  return s;
}

// Writes `lidar` as a 1×N struct array with fields t, scan, delta_pose.
void writeLidar(const std::filesystem::path& p, const std::vector<LidarElement>& elements) {
  mat_t* mat = Mat_CreateVer(p.c_str(), nullptr, MAT_FT_MAT5);
  const char* fields[] = {"t", "scan", "delta_pose"};
  std::size_t dims[2] = {1, elements.size()};
  matvar_t* s = Mat_VarCreateStruct("lidar", 2, dims, fields, 3);
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const LidarElement& e = elements[i];
    Mat_VarSetStructFieldByName(s, "t", i, doubles("t", 1, 1, {e.t}));
    Mat_VarSetStructFieldByName(s, "scan", i, doubles("scan", 1, e.scan.size(), e.scan));
    Mat_VarSetStructFieldByName(s, "delta_pose", i,
                                doubles("delta_pose", 1, e.deltaPose.size(), e.deltaPose));
  }
  Mat_VarWrite(mat, s, MAT_COMPRESSION_ZLIB);
  Mat_VarFree(s);
  Mat_Close(mat);
}

void writeJoint(const std::filesystem::path& p, const std::vector<double>& ts,
                const std::vector<double>& yaw, const std::vector<double>& pitch) {
  mat_t* mat = Mat_CreateVer(p.c_str(), nullptr, MAT_FT_MAT5);
  std::vector<double> angles;  // 2×N column-major
  for (std::size_t k = 0; k < ts.size(); ++k) {
    angles.push_back(yaw[k]);
    angles.push_back(pitch[k]);
  }
  matvar_t* a = doubles("head_angles", 2, ts.size(), angles);
  matvar_t* t = doubles("ts", 1, ts.size(), ts);
  Mat_VarWrite(mat, a, MAT_COMPRESSION_ZLIB);
  Mat_VarWrite(mat, t, MAT_COMPRESSION_ZLIB);
  Mat_VarFree(a);
  Mat_VarFree(t);
  Mat_Close(mat);
}

std::vector<LidarElement> threeScans() {
  return {{10.0, rampScan(1.0), {0.0, 0.0, 0.0}},
          {10.1, rampScan(2.0), {0.5, 0.0, 0.1}},
          {10.2, rampScan(3.0), {0.25, -0.5, -0.3}}};
}

Dataset load(const std::filesystem::path& p) {
  return ThorLoader().load(p.string(), {}, {}, {});
}

}  // namespace

class TestThorLoader : public QObject {
  Q_OBJECT
 private slots:
  void realJointFile() {
    PFSLAM_DATA_FILE(dir, "thor");
    const Dataset d = openDataset(dir.string());
    QCOMPARE(d.format, std::string("thor"));
    QCOMPARE(d.joints.size(), std::size_t(38318));  // head_angles (2, 38318)
    QVERIFY(d.scans.empty());
    QCOMPARE(d.metadata.at("missing_streams"), std::string("lidar"));
    for (const JointSample& j : d.joints) {
      QVERIFY(std::abs(j.angles.neckYaw) < std::numbers::pi);
      QVERIFY(std::abs(j.angles.headPitch) < std::numbers::pi / 2);
    }
    QVERIFY(d.joints.back().t > d.joints.front().t);
    QCOMPARE(d.robot.bodyHeight, 0.93);
  }
  void writtenLidarAndJoint() {
    TempDir tmp;
    writeLidar(tmp / "train_lidar4.mat", threeScans());
    writeJoint(tmp / "train_joint4.mat", {9.9, 10.04, 10.16, 10.3}, {0.1, 0.2, 0.3, 0.4},
               {-0.1, -0.2, -0.3, -0.4});
    const Dataset d = openDataset(tmp.path().string());
    QCOMPARE(d.name, std::string("thor-train_4"));
    QCOMPARE(d.scans.size(), std::size_t(3));
    QCOMPARE(d.joints.size(), std::size_t(4));
    const Scan& s = d.scans[1];
    QCOMPARE(s.t, 10.1);
    QCOMPARE(s.ranges.size(), ThorLoader::kBeams);
    QCOMPARE(s.ranges[100], 3.0F);  // 2.0 + 0.01·100
    QVERIFY(std::abs(s.angleMin + 0.75 * std::numbers::pi) < 1e-6);
    QVERIFY(std::abs(s.angleIncrement - std::numbers::pi / 720) < 1e-7);
    // Nearest joint samples: 10.0 → 9.9? no, 10.04 (0.04 < 0.1); 10.1 → 10.04 (0.06 <
    // 0.06 tie goes to the earlier), 10.2 → 10.16.
    QCOMPARE(d.scans[0].head->neckYaw, 0.2);
    QCOMPARE(d.scans[1].head->neckYaw, 0.2);
    QCOMPARE(d.scans[2].head->headPitch, -0.3);
    // Odometry integrates delta_pose: (0,0,0), (0.5,0,0.1), (0.75,-0.5,-0.2).
    QCOMPARE(d.odometry.size(), std::size_t(3));
    QCOMPARE(d.scans[2].odometry->x, 0.75);
    QCOMPARE(d.scans[2].odometry->y, -0.5);
    QVERIFY(std::abs(d.odometry[2].pose.theta + 0.2) < 1e-12);
    QCOMPARE(d.robot.lidarToBody.translation().z(), 0.48);
    QCOMPARE(int(d.robot.motionSource), int(MotionSource::Odometry));
    // The lidar file alone selects the same run.
    QCOMPARE(openDataset((tmp / "train_lidar4.mat").string()).scans.size(), std::size_t(3));
  }
  void nanAndNegativeRanges() {
    TempDir tmp;
    auto e = threeScans();
    e[0].scan[5] = std::numeric_limits<double>::quiet_NaN();
    writeLidar(tmp / "train_lidar1.mat", e);
    const Dataset d = load(tmp.path());
    QVERIFY(std::isnan(d.scans[0].ranges[5]) && !d.scans[0].valid(5));
    QCOMPARE(d.metadata.at("missing_streams"), std::string("joint"));
    e[2].scan[7] = -0.5;
    writeLidar(tmp / "train_lidar1.mat", e);
    PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "train_lidar1.mat", "'lidar' element 3", "beam 7",
                             "negative");
  }
  void badStructure() {
    TempDir tmp;
    auto e = threeScans();
    e[1].scan.resize(1080);
    writeLidar(tmp / "train_lidar2.mat", e);
    PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "'lidar' element 2", "'scan'", "1×1081", "1×1080");
    e = threeScans();
    e[2].t = 10.05;
    writeLidar(tmp / "train_lidar2.mat", e);
    PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "'lidar'", "time stamp 2", "non-decreasing");
    e = threeScans();
    e[0].deltaPose = {1.0, 2.0};
    writeLidar(tmp / "train_lidar2.mat", e);
    PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "element 1", "'delta_pose'", "1×3");
    std::filesystem::remove(tmp / "train_lidar2.mat");
    writeJoint(tmp / "train_joint2.mat", {1.0, 0.5}, {0, 0}, {0, 0});
    PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "train_joint2.mat", "'ts'", "time stamp 1");
  }
  void truncatedAndMissing() {
    TempDir tmp;
    writeLidar(tmp / "train_lidar3.mat", threeScans());
    const std::string bytes = readBytes(tmp / "train_lidar3.mat");
    for (std::size_t cut :
         {std::size_t(0), std::size_t(100), std::size_t(200), bytes.size() / 2, bytes.size() - 8}) {
      writeText(tmp / "train_lidar3.mat", bytes.substr(0, cut));
      PFSLAM_EXPECT_DATA_ERROR(load(tmp.path()), "train_lidar3.mat");
    }
    TempDir empty;
    PFSLAM_EXPECT_DATA_ERROR(load(empty.path()), "no train_lidarN.mat");
    PFSLAM_EXPECT_DATA_ERROR(load(empty / "train_lidar0.mat"), "train_lidar0.mat");
  }
};

QTEST_GUILESS_MAIN(TestThorLoader)
#include "test_thor_loader.moc"
