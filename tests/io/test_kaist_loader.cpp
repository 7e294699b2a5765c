// KAIST loader: the real calibration files and stereo sample, written sensor CSVs and
// stereo images with exact values, and bad input naming file and line.
#include <QtTest>

#include <numbers>

#include <opencv2/imgcodecs.hpp>

#include "datasets/open_dataset.h"
#include "io/kaist_loader.h"
#include "io/kaist_param.h"
#include "io/stamped_csv.h"
#include "io_test_util.h"
#include "support/temp_dir.h"
#include "support/test_data.h"

using namespace pfslam;
using namespace pfslam::test;

namespace {

// A KAIST folder: copies of the real param/ files plus written sensor data.
void makeFolder(const std::filesystem::path& root, const std::filesystem::path& realParam) {
  std::filesystem::create_directories(root / "param");
  for (const auto& e : std::filesystem::directory_iterator(realParam)) {
    std::filesystem::copy_file(e.path(), root / "param" / e.path().filename());
  }
  writeText(root / "sensor_data/encoder.csv",
            "1544582648735466220,10,20\n1544582648745466220,14,30\n1544582648755466220,14,25\n");
  writeText(root / "sensor_data/fog.csv",
            "1544582648735466220,0.001,0.002,0.003\n1544582648736466220,0,0,-0.0005\n");
  std::string lidar;
  for (int k = 0; k < 2; ++k) {
    lidar += std::to_string(1544582648740000000LL + k * 10000000LL);
    for (int b = 0; b < 286; ++b) {
      lidar += ',';
      lidar += b == 3 ? std::string("0") : std::to_string(5 + b + k);
    }
    lidar += "\n";
  }
  writeText(root / "sensor_data/lidar.csv", lidar);
  const cv::Mat img(560, 1280, CV_8UC1, cv::Scalar(128));
  std::filesystem::create_directories(root / "stereo_images/stereo_left");
  std::filesystem::create_directories(root / "stereo_images/stereo_right");
  for (const char* ns : {"1544582648750000000", "1544582648850000000"}) {
    cv::imwrite((root / "stereo_images/stereo_left" / (std::string(ns) + ".png")).string(), img);
  }
  cv::imwrite((root / "stereo_images/stereo_right/1544582648750000000.png").string(), img);
}

}  // namespace

class TestKaistLoader : public QObject {
  Q_OBJECT
 private slots:
  void realCalibration() {
    PFSLAM_DATA_FILE(param, "kaist_car/param");
    std::map<std::string, std::string> meta;
    const RobotModel r = readKaistCalibration(param, &meta);
    QCOMPARE(int(r.motionSource), int(MotionSource::WheelsAndGyro));
    QCOMPARE(r.metresPerTickLeft, std::numbers::pi * 0.623479 / 4096);
    QCOMPARE(r.metresPerTickRight, std::numbers::pi * 0.622806 / 4096);
    QCOMPARE(r.trackWidth, 1.52439);
    QCOMPARE(r.lidarToBody.translation(), Eigen::Vector3d(0.8349, -0.0126869, 1.76416));
    QCOMPARE(r.lidarToBody.linear()(0, 1), 0.796097);
    QCOMPARE(r.stereoToBody->translation().z(), 1.58411);
    QCOMPARE(r.stereo->width, 1280);
    QCOMPARE(r.stereo->height, 560);
    QVERIFY(std::abs(r.stereo->baseline - 0.4751436) < 1e-6);
    QCOMPARE(r.stereo->leftK.at<double>(0, 0), 8.1690378992770002e+02);
    QCOMPARE(r.stereo->rightP.at<double>(0, 3), -3.6841758740842312e+02);
    QCOMPARE(r.stereo->leftD.cols, 5);
    QCOMPARE(meta.at("lidar.beams"), std::string("286"));
    QCOMPARE(meta.at("kaist.fog_to_vehicle_t"), std::string("-0.335000 -0.035000 0.780000"));
  }
  void realStereoSampleMatchesCalibration() {
    PFSLAM_DATA_FILE(left, "kaist_car/stereo_sample/image_left.png");
    PFSLAM_DATA_FILE(right, "kaist_car/stereo_sample/image_right.png");
    PFSLAM_DATA_FILE(param, "kaist_car/param");
    const RobotModel r = readKaistCalibration(param);
    for (const auto& p : {left, right}) {
      const cv::Mat img = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
      QCOMPARE(img.cols, r.stereo->width);
      QCOMPARE(img.rows, r.stereo->height);
      QCOMPARE(img.type(), CV_8UC1);  // raw Bayer BG
    }
  }
  void realFolderWithoutStreamsIsAnError() {
    PFSLAM_DATA_FILE(root, "kaist_car");
    PFSLAM_EXPECT_DATA_ERROR(openDataset(root.string()), "kaist_car", "no sensor streams");
  }
  void writtenFolderExactValues() {
    PFSLAM_DATA_FILE(param, "kaist_car/param");
    TempDir tmp;
    makeFolder(tmp / "run", param);
    const Dataset d = openDataset((tmp / "run").string());
    QCOMPARE(d.format, std::string("kaist"));
    QCOMPARE(d.wheelTicks.size(), std::size_t(3));
    QCOMPARE(d.wheelTicks[0].left, 0.0);
    QCOMPARE(d.wheelTicks[1].left, 4.0);    // cumulative 10 → 14
    QCOMPARE(d.wheelTicks[1].right, 10.0);  // 20 → 30
    QCOMPARE(d.wheelTicks[2].right, -5.0);  // 30 → 25
    QCOMPARE(d.wheelTicks[1].t, 1544582648745466220LL * 1e-9);
    QCOMPARE(d.fog.size(), std::size_t(2));
    QCOMPARE(d.fog[0].delta, Eigen::Vector3d(0.001, 0.002, 0.003));
    QCOMPARE(d.scans.size(), std::size_t(2));
    const Scan& s = d.scans[1];
    QCOMPARE(s.ranges.size(), std::size_t(286));
    QCOMPARE(s.ranges[10], 16.0F);                    // 5 + 10 + 1
    QVERIFY(std::isinf(s.ranges[3]) && !s.valid(3));  // 0 = no return
    QVERIFY(std::abs(s.angleMin - degToRadF(-5.0)) < 1e-6);
    QVERIFY(std::abs(s.angle(285) - degToRadF(185.0)) < 1e-5);
    QCOMPARE(s.rangeMax, 80.0F);
    QCOMPARE(d.stereo.size(), std::size_t(1));  // the second left image has no right one
    QCOMPARE(d.stereo[0].t, 1544582648750000000LL * 1e-9);
    QVERIFY(d.stereo[0].rightPath.ends_with("stereo_right/1544582648750000000.png"));
    QCOMPARE(d.metadata.at("kaist.stereo_left_without_right"), std::string("1"));
    QCOMPARE(d.metadata.at("missing_streams"), std::string());
  }
  void csvErrorsNameFileAndLine() {
    PFSLAM_EXPECT_DATA_ERROR(parseStampedCsv("1,2,3\n2,4\n", "e.csv", 2), "e.csv:2", "expected 2",
                             "got 1");
    PFSLAM_EXPECT_DATA_ERROR(parseStampedCsv("1,2,3\n2,4,x\n", "e.csv", 2), "e.csv:2", "field 3",
                             "'x'");
    PFSLAM_EXPECT_DATA_ERROR(parseStampedCsv("5,2,3\n4,4,4\n", "e.csv", 2), "e.csv:2",
                             "non-decreasing");
    PFSLAM_EXPECT_DATA_ERROR(parseStampedCsv("5,2,3\n1.5,4,4\n", "e.csv", 2), "e.csv:2",
                             "not an integer");
    const StampedCsv h = parseStampedCsv("timestamp,a,b\n7,1.5,2\n\n8,3,4", "h.csv", 2);
    QCOMPARE(h.times.size(), std::size_t(2));
    QCOMPARE(h.at(1, 1), 4.0);
  }
  void badSensorFiles() {
    PFSLAM_DATA_FILE(param, "kaist_car/param");
    TempDir tmp;
    makeFolder(tmp / "run", param);
    const auto load = [&] { return KaistLoader().load((tmp / "run").string(), {}, {}, {}); };
    const std::string lidar = readBytes(tmp / "run/sensor_data/lidar.csv");
    writeText(tmp / "run/sensor_data/lidar.csv", lidar.substr(0, lidar.size() - 20));
    PFSLAM_EXPECT_DATA_ERROR(load(), "lidar.csv:2");  // truncated second row
    std::string neg = lidar;
    neg.replace(neg.find(",5,"), 3, ",-5,");
    writeText(tmp / "run/sensor_data/lidar.csv", neg);
    PFSLAM_EXPECT_DATA_ERROR(load(), "lidar.csv", "row 1, beam 0", "negative");
    writeText(tmp / "run/sensor_data/lidar.csv", lidar);
    writeText(tmp / "run/sensor_data/fog.csv", "10,0,0,nan\n");
    PFSLAM_EXPECT_DATA_ERROR(load(), "fog.csv", "row 1", "finite");
    writeText(tmp / "run/sensor_data/fog.csv", "10,0,0,0\n");
    writeText(tmp / "run/sensor_data/encoder.csv", "10,1,1\n9,2,2\n");
    PFSLAM_EXPECT_DATA_ERROR(load(), "encoder.csv:2", "earlier than the previous");
  }
  void badParamFiles() {
    PFSLAM_EXPECT_DATA_ERROR(
        parseKaistEncoder("Encoder resolution: four\n", "EncoderParameter.txt"),
        "EncoderParameter.txt:1", "'Encoder resolution'", "'four'");
    PFSLAM_EXPECT_DATA_ERROR(parseKaistEncoder("Encoder resolution: 4096\n", "E.txt"), "E.txt",
                             "missing 'Encoder left wheel diameter:'");
    PFSLAM_EXPECT_DATA_ERROR(
        parseKaistExtrinsic("RPY: 0 0 0\nR: 1 0 0 0 1 0 0 0\nT: 0 0 0\n", "V.txt"), "V.txt",
        "'R' expected 9 numbers, got 8");
    PFSLAM_EXPECT_DATA_ERROR(
        parseKaistExtrinsic("RPY: 0 0 0\nR: 2 0 0 0 1 0 0 0 1\nT: 0 0 0\n", "V.txt"), "V.txt",
        "not a rotation");
    PFSLAM_EXPECT_DATA_ERROR(parseKaistLidar("FOV: 190\nStart angle: -5\nEnd angle: 100\n"
                                             "Angular resolution: 0.666\nMax range: 80\n",
                                             "lidar_param.txt"),
                             "lidar_param.txt", "FOV");
    PFSLAM_DATA_FILE(param, "kaist_car/param");
    TempDir tmp;
    makeFolder(tmp / "run", param);
    writeText(tmp / "run/param/left_camera.yaml", "%YAML:1.0\n---\nimage_width: [1280\n");
    PFSLAM_EXPECT_DATA_ERROR(KaistLoader().load((tmp / "run").string(), {}, {}, {}),
                             "left_camera.yaml");
    // fuzz_kaist_folder's crash: "data:" mutated to ":aadt" made cv::FileStorage throw
    // std::length_error, not cv::Exception, and the process ended in std::terminate.
    writeText(tmp / "run/param/left_camera.yaml",
              "%YAML:1.0\n---\nimage_width: 1280\nimage_height: 560\n"
              "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
              "   :aadt [ 8.1690378992770002e+02, 5.0510166700000003e-01,\n"
              "       6.0850726281690004e+02, 0., 8.1156803828490001e+02,\n"
              "       2.6:47599764440002e+02, 0., 0., 1. ]\n");
    PFSLAM_EXPECT_DATA_ERROR(KaistLoader().load((tmp / "run").string(), {}, {}, {}),
                             "left_camera.yaml", "malformed OpenCV YAML");
    // fuzz_kaist_folder's out-of-memory input, rebuilt: a matrix declaring 100000 ×
    // 100000 with 9 values. Before: cv::FileNode >> Mat allocated the 80 GB first
    // (ASan: out of memory); after: the declared size is refused before reading.
    writeText(tmp / "run/param/left_camera.yaml",
              "%YAML:1.0\n---\nimage_width: 1280\nimage_height: 560\n"
              "camera_matrix: !!opencv-matrix\n   rows: 100000\n   cols: 100000\n   dt: d\n"
              "   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]\n");
    PFSLAM_EXPECT_DATA_ERROR(KaistLoader().load((tmp / "run").string(), {}, {}, {}),
                             "left_camera.yaml", "'camera_matrix' expected a 3×3 opencv-matrix",
                             "got rows 100000, cols 100000, 9 values");
    std::filesystem::remove(tmp / "run/param/Vehicle2Lidar.txt");
    PFSLAM_EXPECT_DATA_ERROR(KaistLoader().load((tmp / "run").string(), {}, {}, {}),
                             "Vehicle2Lidar.txt", "no such file");
  }

 private:
  static float degToRadF(double d) { return static_cast<float>(d * std::numbers::pi / 180.0); }
};

QTEST_GUILESS_MAIN(TestKaistLoader)
#include "test_kaist_loader.moc"
