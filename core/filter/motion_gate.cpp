#include "filter/motion_gate.h"

#include <cmath>

#include "geometry/pose2.h"

namespace pfslam {

void MotionGate::reset() {
  started_ = false;
  travelled_ = turned_ = 0.0;
  lastUpdateT_ = 0.0;
}

void MotionGate::addIncrement(const Pose2& u) {
  travelled_ += std::hypot(u.x, u.y);
  turned_ += std::abs(u.theta);
}

void MotionGate::setDisplacement(double distance, double angle) {
  travelled_ = distance;
  turned_ = std::abs(angle);
}

bool MotionGate::due(double t, double turnRate) const {
  if (!started_) return true;
  const MotionGateThresholds& g = limits_;
  if (g.distance <= 0.0 && g.angle <= 0.0) return true;
  if (g.distance > 0.0 && travelled_ >= g.distance) return true;
  if (g.angle > 0.0 && turned_ >= g.angle) return true;
  if (g.period > 0.0 && t - lastUpdateT_ >= g.period) return true;
  return g.maxTurnRate > 0.0 && turnRate > g.maxTurnRate;
}

void MotionGate::restart(double t) {
  started_ = true;
  travelled_ = turned_ = 0.0;
  lastUpdateT_ = t;
}

}  // namespace pfslam
