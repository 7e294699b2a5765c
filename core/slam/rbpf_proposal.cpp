#include "slam/rbpf_proposal.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "geometry/angle.h"

namespace pfslam {
namespace {

// log p(x | x', σ) of the odometry Gaussian, x' the prediction; errors in x' frame.
double logPrior(const Pose2& x, const Pose2& predicted, const Eigen::Vector2d& sigmas) {
  const Pose2 e = Pose2::between(predicted, x);
  const double ex = e.x / sigmas.x(), ey = e.y / sigmas.x(), et = e.theta / sigmas.y();
  return -0.5 * (ex * ex + ey * ey + et * et);
}

Pose2 sampleOdometry(const Pose2& predicted, const Eigen::Vector2d& sigmas, RandomStream& random) {
  const double nx = random.gaussian(), ny = random.gaussian(), nt = random.gaussian();
  return predicted * Pose2{sigmas.x() * nx, sigmas.x() * ny, sigmas.y() * nt};
}

// Draws from N(mean, covariance) (world x, y, θ).
Pose2 sampleGaussian(const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance,
                     RandomStream& random) {
  const Eigen::LLT<Eigen::Matrix3d> llt(covariance);
  const Eigen::Vector3d n(random.gaussian(), random.gaussian(), random.gaussian());
  const Eigen::Vector3d x = mean + llt.matrixL() * n;
  return {x.x(), x.y(), wrapAngle(x.z())};
}

}  // namespace

Eigen::Vector2d odometrySigmas(const Pose2& u, const RbpfOptions& o) {
  const double t = std::hypot(u.x, u.y), r = std::abs(wrapAngle(u.theta));
  return {o.srr * t + o.srt * r + o.sigmaXY0, o.str * t + o.stt * r + o.sigmaTheta0};
}

ProposalResult improvedProposal(const LikelihoodField& field,
                                const std::vector<Eigen::Vector2f>& endpoints,
                                const Pose2& previous, const Pose2& increment, const RbpfOptions& o,
                                RandomStream& random) {
  const Pose2 predicted = previous * increment;
  const Eigen::Vector2d sigmas = odometrySigmas(increment, o);
  const int stride = o.match.beamStride;
  ProposalResult result;
  const Eigen::Vector3d prior = o.matchPriorGain * odometryPrior(sigmas.x(), sigmas.y(), o.sigma);
  const RefinedMatch match = refineScan(field, endpoints, predicted, o.match, prior);
  if (!match.ok) {
    result.pose = sampleOdometry(predicted, sigmas, random);
    result.logEta = field.logLikelihood(endpoints, result.pose, stride);
    return result;
  }
  // τ_j on the lattice around x̂, as log values; offsets relative to x̂ (world axes).
  const int k = o.sampleHalfSteps;
  std::vector<std::pair<Eigen::Vector3d, double>> samples;
  samples.reserve(static_cast<std::size_t>((2 * k + 1) * (2 * k + 1) * (2 * k + 1)));
  double maxLog = -1e300;
  for (int i = -k; i <= k; ++i) {
    for (int j = -k; j <= k; ++j) {
      for (int l = -k; l <= k; ++l) {
        const Eigen::Vector3d offset(i * o.sampleStepXY, j * o.sampleStepXY, l * o.sampleStepTheta);
        const Pose2 x{match.pose.x + offset.x(), match.pose.y + offset.y(),
                      match.pose.theta + offset.z()};
        const double logTau =
            field.logLikelihood(endpoints, x, stride) + logPrior(x, predicted, sigmas);
        samples.emplace_back(offset, logTau);
        maxLog = std::max(maxLog, logTau);
      }
    }
  }
  double eta = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (auto& [offset, logTau] : samples) {
    logTau = std::exp(logTau - maxLog);  // now τ_j / max τ
    eta += logTau;
    mean += logTau * offset;
  }
  mean /= eta;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& [offset, tau] : samples) {
    const Eigen::Vector3d d = offset - mean;
    covariance += tau * d * d.transpose();
  }
  covariance /= eta;
  covariance(0, 0) += o.minSigmaXY * o.minSigmaXY;
  covariance(1, 1) += o.minSigmaXY * o.minSigmaXY;
  covariance(2, 2) += o.minSigmaTheta * o.minSigmaTheta;
  const Eigen::Vector3d centre(match.pose.x, match.pose.y, match.pose.theta);
  result.pose = sampleGaussian(centre + mean, covariance, random);
  result.logEta = maxLog + std::log(eta);
  result.matched = true;
  result.covariance = covariance;
  return result;
}

}  // namespace pfslam
