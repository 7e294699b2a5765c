// Simulated Kinect frames, checked by inverting the documented ECE276A formulas
// (data README): disparity d → dd = −0.00304·d + 3.31, depth = 1.03/dd; pixel
// (i = column, j = row) → optical point ((i − cx)/fx, (j − cy)/fy, 1)·depth; its colour
// at rgb_i = (526.37·i + 19276 − 7877.07·dd)/585.051, rgb_j = (526.37·j + 16662)/585.051.
#include <QtTest>

#include <cmath>

#include "sim/rgbd_renderer.h"
#include "sim/simulator.h"

using namespace pfslam;
using namespace pfslam::sim;

namespace {

struct Inverted {
  bool valid = false;
  Eigen::Vector3d world;
  cv::Vec3b colour;
};

Inverted invertPixel(const RgbdImages& im, const RobotModel& robot, const Pose2& body, int i,
                     int j) {
  Inverted out;
  const double d = im.disparity.at<std::uint16_t>(j, i);
  const double dd = -0.00304 * d + 3.31;
  if (!(dd > 0.0)) return out;
  const double depth = 1.03 / dd;
  const PinholeIntrinsics& k = *robot.depthIntrinsics;
  const Eigen::Vector3d optical((i - k.cx) / k.fx * depth, (j - k.cy) / k.fy * depth, depth);
  const Eigen::Vector3d b = *robot.depthCameraToBody * optical;
  out.world = {body.x + std::cos(body.theta) * b.x() - std::sin(body.theta) * b.y(),
               body.y + std::sin(body.theta) * b.x() + std::cos(body.theta) * b.y(), b.z()};
  const long ri = std::lround((526.37 * i + 19276.0 - 7877.07 * dd) / 585.051);
  const long rj = std::lround((526.37 * j + 16662.0) / 585.051);
  if (ri < 0 || rj < 0 || ri >= im.rgb.cols || rj >= im.rgb.rows) return out;
  out.colour = im.rgb.at<cv::Vec3b>(static_cast<int>(rj), static_cast<int>(ri));
  out.valid = true;
  return out;
}

// The exact floor point seen by depth pixel (i, j): the optical ray meets z = 0.
Eigen::Vector2d exactFloorPoint(const RobotModel& robot, const Pose2& body, int i, int j) {
  const PinholeIntrinsics& k = *robot.depthIntrinsics;
  const Eigen::Isometry3d& c = *robot.depthCameraToBody;
  const Eigen::Vector3d ray =
      c.linear() * Eigen::Vector3d((i - k.cx) / k.fx, (j - k.cy) / k.fy, 1.0);
  const double t = -c.translation().z() / ray.z();
  const Eigen::Vector3d b = c.translation() + t * ray;
  return {body.x + std::cos(body.theta) * b.x() - std::sin(body.theta) * b.y(),
          body.y + std::sin(body.theta) * b.x() + std::cos(body.theta) * b.y()};
}

}  // namespace

class TestSimRgbd : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    SimOptions o;
    o.seed = 1;
    o.sensors.rgbdRate = 0.0;
    sim_ = std::make_unique<Simulation>(o);
  }

  // Floor pixels invert to floor points at the right world place with the floor colour
  // of that place; wall pixels invert to points on a solid.
  void floorPixelsInvertToTheFloor() {
    for (double t : {12.0, 40.0, 75.0, 110.0}) {
      const Pose2 body = sim_->path().pose(t);
      const RgbdImages im = sim_->renderFrame(0, t);
      const RobotModel& robot = sim_->robot();
      int floor = 0, placed = 0, coloured = 0, walls = 0, onSolid = 0;
      for (int j = 0; j < 480; j += 6) {
        for (int i = 0; i < 640; i += 6) {
          const Inverted p = invertPixel(im, robot, body, i, j);
          if (!p.valid) continue;
          if (std::abs(p.world.z()) < 0.05) {
            ++floor;
            const Eigen::Vector2d exact = exactFloorPoint(robot, body, i, j);
            const double depth = 1.03 / (-0.00304 * im.disparity.at<std::uint16_t>(j, i) + 3.31);
            // Disparity quantisation and noise: ~1.2 cm of depth per unit at 2 m.
            placed += (p.world.head<2>() - exact).norm() < 0.01 + 0.01 * depth * depth;
            const cv::Vec3b truth = sim_->world().floorColour(exact);
            coloured += cv::norm(cv::Vec3i(truth) - cv::Vec3i(p.colour)) < 1.0;
          } else if (p.world.z() > 0.05) {
            ++walls;
            onSolid += sim_->world().clearance(p.world.head<2>()) < 0.1;
          }
        }
      }
      QVERIFY2(floor > 2000, qPrintable(QString("t=%1: %2 floor pixels").arg(t).arg(floor)));
      QVERIFY2(placed > 0.97 * floor, qPrintable(QString("%1 of %2").arg(placed).arg(floor)));
      QVERIFY2(coloured > 0.95 * floor, qPrintable(QString("%1 of %2").arg(coloured).arg(floor)));
      QVERIFY2(onSolid > 0.95 * walls, qPrintable(QString("%1 of %2").arg(onSolid).arg(walls)));
    }
  }

  void pixelsWithoutReturnAreInvalid() {
    // The bottom row sees the floor 0.49 m away along the optical axis: nearer than a
    // minimum depth of 0.6 m, so no return there.
    SensorOptions o;
    o.minDepth = 0.6;
    const RgbdImages im =
        renderRgbd(sim_->world(), sim_->robot(), sim_->path().pose(30.0), o, 1, 0);
    int invalid = 0;
    for (int i = 0; i < 640; ++i) invalid += im.disparity.at<std::uint16_t>(479, i) == kNoDisparity;
    QCOMPARE(invalid, 640);
    QVERIFY(-0.00304 * kNoDisparity + 3.31 < 0.0);  // dd < 0: no valid depth
    // With the default 0.45 m the same row measures.
    const RgbdImages im2 = sim_->renderFrame(0, 30.0);
    QVERIFY(im2.disparity.at<std::uint16_t>(479, 320) != kNoDisparity);
  }

  void deterministicPerFrameIndex() {
    const RgbdImages a = sim_->renderFrame(3, 50.0), b = sim_->renderFrame(3, 50.0);
    const RgbdImages c = sim_->renderFrame(4, 50.0);  // other noise stream
    QCOMPARE(cv::countNonZero(a.disparity != b.disparity), 0);
    QVERIFY(cv::countNonZero(a.disparity != c.disparity) > 1000);
    cv::Mat diff;
    cv::absdiff(a.rgb, c.rgb, diff);
    QCOMPARE(cv::countNonZero(diff.reshape(1)), 0);  // colours carry no noise
  }

 private:
  std::unique_ptr<Simulation> sim_;
};

QTEST_GUILESS_MAIN(TestSimRgbd)
#include "test_sim_rgbd.moc"
