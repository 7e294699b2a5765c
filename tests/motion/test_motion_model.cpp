// Differential drive and odometry increments, and the motion-noise statistics.
#include <QtTest>

#include <cmath>
#include <numbers>

#include "motion/motion_model.h"

using namespace pfslam;

class TestMotionModel : public QObject {
  Q_OBJECT
 private slots:
  void constantTwistDrivesAClosedCircle() {
    // v = 0.5 m/s, ω = 0.25 rad/s → radius v/ω = 2 m, period 2π/ω ≈ 25.1 s.
    const double v = 0.5, omega = 0.25, tau = 0.001;
    const int steps = static_cast<int>(std::lround(2.0 * std::numbers::pi / omega / tau));
    MotionInput in;
    in.kind = MotionInput::Kind::DiffDrive;
    in.v = v;
    in.omega = omega;
    in.tau = tau;
    Pose2 pose;
    double maxDistanceFromCentre = 0.0, minDistanceFromCentre = 1e9;
    for (int i = 0; i < steps; ++i) {
      pose = predictPose(pose, motionIncrement(in));
      const double r = std::hypot(pose.x, pose.y - v / omega);  // centre at (0, 2)
      maxDistanceFromCentre = std::max(maxDistanceFromCentre, r);
      minDistanceFromCentre = std::min(minDistanceFromCentre, r);
    }
    // Euler steps of τ = 1 ms drift by O(τ·v) per revolution.
    QVERIFY2(std::hypot(pose.x, pose.y) < 2e-3, "circle closes");
    QVERIFY(std::abs(maxDistanceFromCentre - 2.0) < 2e-3);
    QVERIFY(std::abs(minDistanceFromCentre - 2.0) < 2e-3);
  }
  void eulerStepMatchesTheFormula() {
    MotionInput in;
    in.kind = MotionInput::Kind::DiffDrive;
    in.v = 2.0;
    in.omega = 1.0;
    in.tau = 0.1;
    const Pose2 start{1.0, 2.0, 0.5};
    const Pose2 p = predictPose(start, motionIncrement(in));
    QVERIFY(std::abs(p.x - (1.0 + 0.2 * std::cos(0.5))) < 1e-12);
    QVERIFY(std::abs(p.y - (2.0 + 0.2 * std::sin(0.5))) < 1e-12);
    QVERIFY(std::abs(p.theta - 0.6) < 1e-12);
  }
  void odometryIncrementIsComposedInTheParticleFrame() {
    MotionInput in;
    in.kind = MotionInput::Kind::OdometryDelta;
    in.delta = Pose2{1.0, 0.0, std::numbers::pi / 2};
    const Pose2 p = predictPose(Pose2{0.0, 0.0, std::numbers::pi / 2}, motionIncrement(in));
    QVERIFY(std::abs(p.x) < 1e-12 && std::abs(p.y - 1.0) < 1e-12);
    QVERIFY(std::abs(std::abs(p.theta) - std::numbers::pi) < 1e-12);
  }
  void noiseHasTheConfiguredSpread() {
    MotionOptions o;
    o.sigmaX = 0.02;
    o.sigmaTheta = 0.01;
    o.alpha3 = 0.01;  // σ_trans = 0.1 · trans
    const Pose2 inc{1.0, 0.0, 0.0};
    const int n = 20000;
    double sumX = 0, sumX2 = 0, sumT2 = 0;
    for (int i = 0; i < n; ++i) {
      RandomStream r(3, 0, i);
      const Pose2 s = sampleIncrement(inc, o, r);
      sumX += s.x;
      sumX2 += (s.x - 1.0) * (s.x - 1.0);
      sumT2 += s.theta * s.theta;
    }
    const double expectedVarX = 0.02 * 0.02 + 0.1 * 0.1;
    QVERIFY(std::abs(sumX / n - 1.0) < 0.005);
    QVERIFY(std::abs(sumX2 / n / expectedVarX - 1.0) < 0.05);
    QVERIFY(std::abs(std::sqrt(sumT2 / n) - 0.01) < 0.0005);
  }
  void backwardAndSidewaysStepsDrawTheNoiseOfTheirSmallTurn() {
    // Heading noise from rotation alone (α1 = 0.1: σ = 0.32 × the turn). A step of 5 cm
    // backwards, or 2 mm sideways while turning in place by 0.1 rad (the jitter of a
    // robot turning on the spot), turns the robot by 0 and 0.1 rad; read as atan2(δy, δx)
    // they would be half and quarter turns, with σ_θ ≈ 1.4 and 0.7 rad.
    MotionOptions o;
    o.alpha1 = 0.1;
    const auto headingSpread = [&](const Pose2& inc) {
      double sum2 = 0.0;
      const int n = 4000;
      for (int i = 0; i < n; ++i) {
        RandomStream r(5, 0, i);
        const double e =
            std::remainder(sampleIncrement(inc, o, r).theta - inc.theta, 2.0 * std::numbers::pi);
        sum2 += e * e;
      }
      return std::sqrt(sum2 / n);
    };
    const double backward = headingSpread({-0.05, 0.0, 0.0});
    const double sideways = headingSpread({0.0, 0.002, 0.1});
    const double forwardTurn = headingSpread({0.0, 0.0, 0.1});  // rot1 = 0: all in rot2
    qInfo("heading σ: backward %.4f, sideways while turning %.4f, turning %.4f rad", backward,
          sideways, forwardTurn);
    QVERIFY(backward < 1e-9);  // a straight step: no turn, no rotation noise
    // 2 mm is below directionTranslation (1 cm): rot1 = 0, the 0.1 rad turn is rot2.
    QVERIFY(std::abs(sideways - forwardTurn) < 1e-9);
    QVERIFY(std::abs(forwardTurn - std::sqrt(0.1) * 0.1) < 0.003);
    // A step of 2 cm at 45° does have a direction: rot1 = rot2 = π/4 and back.
    const double diagonal = headingSpread({0.02, 0.02, 0.0});
    QVERIFY(std::abs(diagonal - std::sqrt(0.1) * std::sqrt(2.0) * std::numbers::pi / 4) < 0.01);
  }
  void stationaryIncrementsStayNoiseFree() {
    MotionOptions o;
    o.sigmaX = o.sigmaY = o.sigmaTheta = 0.1;
    RandomStream r(1, 2, 3);
    const Pose2 s = sampleIncrement(Pose2{}, o, r);
    QCOMPARE(s.x, 0.0);
    QCOMPARE(s.theta, 0.0);
  }
};

QTEST_GUILESS_MAIN(TestMotionModel)
#include "test_motion_model.moc"
