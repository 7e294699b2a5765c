#include "slam/rbpf_proposal.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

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

// (H + Σ_odo⁻¹)⁻¹ at `pose`: H the scan's information, Σ_odo = diag(σ_xy², σ_xy², σ_θ²).
Eigen::Matrix3d laplaceCovariance(const LikelihoodField& field,
                                  const std::vector<Eigen::Vector2f>& endpoints, const Pose2& pose,
                                  int stride, const Eigen::Vector2d& sigmas) {
  Eigen::Matrix3d information = scanInformation(field, endpoints, pose, stride);
  information(0, 0) += 1.0 / (sigmas.x() * sigmas.x());
  information(1, 1) += 1.0 / (sigmas.x() * sigmas.x());
  information(2, 2) += 1.0 / (sigmas.y() * sigmas.y());
  return information.inverse();
}

// Mahalanobis norm of x's offset from the prediction under the odometry model's σ
// (logPrior's metric): 0 at the prediction, 1 at one standard deviation.
double odometrySigmaDistance(const Pose2& x, const Pose2& predicted,
                             const Eigen::Vector2d& sigmas) {
  return std::sqrt(-2.0 * logPrior(x, predicted, sigmas));
}

// The motion model's prediction x' of one particle with its odometry σ (σ_xy m, σ_θ rad)
// and how far (in those σ) a wide recovery may move it; maxSigmas 0 = anywhere.
struct BoundedPrediction {
  Pose2 pose;
  Eigen::Vector2d sigmas;
  double maxSigmas = 0.0;
};

// The wide-window recovery of rbpf_options.h: replaces `match` (and the motion prior's
// centre `priorCentre`) when the branch-and-bound match explains the scan better and lies
// within maxSigmas odometry σ of the prediction or explains more than wideFarFraction of
// the endpoints.
void wideRecover(const LikelihoodField& field, const std::vector<Eigen::Vector2f>& endpoints,
                 const BoundedPrediction& predicted, const Eigen::Vector3d& prior,
                 const RbpfOptions& o, RefinedMatch& match, Pose2& priorCentre) {
  WideMatchOptions wide = o.wide;
  wide.beamStride = o.match.beamStride;
  const WideMatchResult w = wideMatch(field.grid(), o.sigma, endpoints, predicted.pose, wide);
  if (w.meanScore < o.wideMinScore) return;
  const RefinedMatch r = refineScan(field, endpoints, w.pose, o.match, prior);
  if (!r.ok || r.matchedFraction <= match.matchedFraction) return;
  if (predicted.maxSigmas > 0.0 && r.matchedFraction <= o.wideFarFraction &&
      odometrySigmaDistance(r.pose, predicted.pose, predicted.sigmas) > predicted.maxSigmas)
    return;
  match = r;
  priorCentre = r.pose;
}

// The loop closure of a revisit (rbpf_options.h: wideOldMap): the wide search and the
// local match scored on the old map alone; when the wide pose's old-map score is higher
// by wideOldMapMargin than the local match's and than any distinct pose's (OldMapMatch::
// closes) it replaces `match`, refined with the endpoints on old map only
// (with all of them, those near the drifted recent map would pull it back).
void oldMapRecover(const LikelihoodField& field, const std::vector<Eigen::Vector2f>& endpoints,
                   const Pose2& predicted, const Eigen::Vector3d& prior, const RbpfOptions& o,
                   double before, RefinedMatch& match, Pose2& priorCentre) {
  WideMatchOptions wide = o.wide;
  wide.beamStride = o.match.beamStride;
  wide.linearWindow = o.wideOldMapWindow;
  const OldMapMatch m =
      oldMapMatch(field.grid(), o.sigma, endpoints, predicted, match.pose, wide, before);
  if (!m.closes(o.wideOldMapMargin)) return;
  const RefinedMatch r = refineScan(field, m.endpoints, m.candidate.pose, o.match, prior);
  if (!r.ok) return;
  match = r;
  priorCentre = r.pose;
}

// The offset of `match` from `predicted` (world xy) along the largest eigenvector of the
// scan information's xy block at the match, in odometry σ_xy.
double strongAxisResidual(const LikelihoodField& field,
                          const std::vector<Eigen::Vector2f>& endpoints, const Pose2& match,
                          const Pose2& predicted, int stride, double sigmaXY) {
  const Eigen::Matrix2d h = scanInformation(field, endpoints, match, stride).topLeftCorner<2, 2>();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(h);
  const Eigen::Vector2d strong = eigen.eigenvectors().col(1);  // eigenvalues ascending
  const Eigen::Vector2d offset(match.x - predicted.x, match.y - predicted.y);
  return strong.dot(offset) / sigmaXY;
}

}  // namespace

Eigen::Vector2d odometrySigmas(const Pose2& u, const RbpfOptions& o) {
  const double t = std::hypot(u.x, u.y), r = std::abs(wrapAngle(u.theta));
  const MotionOptions& m = o.motion;  // GMapping's linear model (rbpf_options.h)
  return {m.alpha3 * t + m.alpha4 * r + m.sigmaX, m.alpha2 * t + m.alpha1 * r + m.sigmaTheta};
}

ProposalResult improvedProposal(const LikelihoodField& field,
                                const std::vector<Eigen::Vector2f>& endpoints,
                                const Pose2& previous, const Pose2& increment, const RbpfOptions& o,
                                RandomStream& random, const RevisitCue& revisit,
                                double priorScale) {
  const Pose2 predicted = previous * increment;
  const Eigen::Vector2d sigmas = odometrySigmas(increment, o);
  const int stride = o.match.beamStride;
  ProposalResult result;
  const Eigen::Vector3d prior =
      o.matchPriorGain * priorScale * odometryPrior(sigmas.x(), sigmas.y(), o.sigma);
  RefinedMatch match = refineScan(field, endpoints, predicted, o.match, prior);
  if (o.adaptivePrior && match.ok)
    result.strongResidual =
        strongAxisResidual(field, endpoints, match.pose, predicted, stride, sigmas.x());
  Pose2 priorCentre = predicted;  // of the motion prior in τ
  if (o.wideMatch && revisit.due && o.wideOldMap) {
    oldMapRecover(field, endpoints, predicted, prior, o, revisit.before, match, priorCentre);
    result.recovered = !(priorCentre == predicted);
  } else if (o.wideMatch && (revisit.due || match.matchedFraction < o.wideMatchBelow)) {
    // A loop closure at a revisit may move the pose by the drift since: not bounded.
    const BoundedPrediction bounded{predicted, sigmas, revisit.due ? 0.0 : o.wideMaxSigmas};
    wideRecover(field, endpoints, bounded, prior, o, match, priorCentre);
    result.recovered = !(priorCentre == predicted);
  }
  if (result.recovered) result.strongResidual = std::numeric_limits<double>::quiet_NaN();
  if (!match.ok) {
    result.pose = sampleOdometry(predicted, sigmas, random);
    result.mean = predicted;
    result.logEta = field.logLikelihood(endpoints, result.pose, stride);
    return result;
  }
  // τ_j on the lattice around x̂, as log values; offsets relative to x̂ (world axes).
  const int k = o.sampleHalfSteps;
  std::vector<std::pair<Eigen::Vector3d, double>> samples;
  samples.reserve(static_cast<std::size_t>((2 * k + 1) * (2 * k + 1) * (2 * k + 1)));
  std::vector<double> logZ;  // log p(z | m, x_j) in the lattice's (i, j, l) order
  field.latticeLogLikelihoods(endpoints, match.pose, k, o.sampleStepXY, o.sampleStepTheta, stride,
                              logZ);
  double maxLog = -1e300;
  for (int i = -k; i <= k; ++i) {
    for (int j = -k; j <= k; ++j) {
      for (int l = -k; l <= k; ++l) {
        const Eigen::Vector3d offset(i * o.sampleStepXY, j * o.sampleStepXY, l * o.sampleStepTheta);
        const Pose2 x{match.pose.x + offset.x(), match.pose.y + offset.y(),
                      match.pose.theta + offset.z()};
        const double logTau = logZ[samples.size()] + logPrior(x, priorCentre, sigmas);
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
  if (o.hessianCovariance)
    covariance = laplaceCovariance(field, endpoints, match.pose, stride, sigmas);
  covariance(0, 0) += o.minSigmaXY * o.minSigmaXY;
  covariance(1, 1) += o.minSigmaXY * o.minSigmaXY;
  covariance(2, 2) += o.minSigmaTheta * o.minSigmaTheta;
  const Eigen::Vector3d mu = Eigen::Vector3d(match.pose.x, match.pose.y, match.pose.theta) + mean;
  result.pose = sampleGaussian(mu, covariance, random);
  result.mean = {mu.x(), mu.y(), wrapAngle(mu.z())};
  result.logEta = maxLog + std::log(eta);
  result.matched = true;
  result.covariance = covariance;
  return result;
}

}  // namespace pfslam
