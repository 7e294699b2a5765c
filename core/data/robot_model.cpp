#include "data/robot_model.h"

#include <cmath>

namespace pfslam {

Pose2 RobotModel::lidarPose2() const {
  const Eigen::Matrix3d r = lidarToBody.linear();
  const Eigen::Vector3d t = lidarToBody.translation();
  return {t.x(), t.y(), std::atan2(r(1, 0), r(0, 0))};
}

}  // namespace pfslam
