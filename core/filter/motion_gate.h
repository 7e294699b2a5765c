#pragma once
// MotionGate: the update-after-motion rule shared by the engines (GMapping's
// linearUpdate / angularUpdate / temporalUpdate, Grisetti, Stachniss, Burgard, IEEE T-RO
// 2007; the ECE276A reports skip stationary steps). An update (a filter update in
// "rbpf", a map integration in "pf") is due when, since the last one,
//  - the motion reached `distance` metres or `angle` radians, or
//  - `period` seconds passed, or
//  - the robot turns faster than `maxTurnRate` rad/s (measured between two scans),
// and always before the first update. A 0 disables its criterion; with distance and
// angle both 0 every scan is due.
// The motion since the last update is fed either as odometry increments (the path
// length and the absolute turn accumulate: "rbpf") or as one displacement between the
// pose of the last update and the pose now ("pf", whose best particle may change).

namespace pfslam {

struct Pose2;

struct MotionGateThresholds {
  double distance = 0.0;     // m
  double angle = 0.0;        // rad
  double period = 0.0;       // s
  double maxTurnRate = 0.0;  // rad/s
};

class MotionGate {
 public:
  explicit MotionGate(const MotionGateThresholds& thresholds = {}) : limits_(thresholds) {}

  // Forgets every update: the next check is due.
  void reset();
  // An odometry increment (body frame of the previous pose).
  void addIncrement(const Pose2& increment);
  // The motion since the last update as one displacement (m, rad), replacing the sum.
  void setDisplacement(double distance, double angle);
  // Whether an update is due at time t (s); turnRate (rad/s) is the heading change
  // between the previous scan and this one over their time difference (0 if unknown).
  bool due(double t, double turnRate = 0.0) const;
  // An update happened at time t: the motion since it starts from zero.
  void restart(double t);

  bool started() const { return started_; }
  double travelled() const { return travelled_; }
  double turned() const { return turned_; }

 private:
  MotionGateThresholds limits_;
  bool started_ = false;
  double travelled_ = 0.0, turned_ = 0.0;  // since the last update (m, rad)
  double lastUpdateT_ = 0.0;               // s
};

}  // namespace pfslam
