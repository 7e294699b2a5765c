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

// (H + Σ_odo⁻¹)⁻¹: H the scan's information at the match, Σ_odo = diag(σ_xy², σ_xy², σ_θ²).
Eigen::Matrix3d laplaceCovariance(Eigen::Matrix3d information, const Eigen::Vector2d& sigmas) {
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
// xy block of `information` (the scan information at the match), in odometry σ_xy.
double strongAxisResidual(const Eigen::Matrix3d& information, const Pose2& match,
                          const Pose2& predicted, double sigmaXY) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(information.topLeftCorner<2, 2>());
  const Eigen::Vector2d strong = eigen.eigenvectors().col(1);  // eigenvalues ascending
  const Eigen::Vector2d offset(match.x - predicted.x, match.y - predicted.y);
  return strong.dot(offset) / sigmaXY;
}

// Step 1 and 1b of the header: the local match from the prediction and, when due, the
// wide-window recovery; sets result.recovered and returns the motion prior's centre.
Pose2 matchWithRecovery(const LikelihoodField& field, const std::vector<Eigen::Vector2f>& endpoints,
                        const BoundedPrediction& predicted, const Eigen::Vector3d& prior,
                        const RbpfOptions& o, const RevisitCue& revisit, RefinedMatch& match,
                        ProposalResult& result) {
  match = refineScan(field, endpoints, predicted.pose, o.match, prior);
  Pose2 priorCentre = predicted.pose;
  if (o.wideMatch && revisit.due && o.wideOldMap) {
    oldMapRecover(field, endpoints, predicted.pose, prior, o, revisit.before, match, priorCentre);
  } else if (o.wideMatch && (revisit.due || match.matchedFraction < o.wideMatchBelow)) {
    // A loop closure at a revisit may move the pose by the drift since: not bounded.
    const BoundedPrediction bounded{predicted.pose, predicted.sigmas,
                                    revisit.due ? 0.0 : o.wideMaxSigmas};
    wideRecover(field, endpoints, bounded, prior, o, match, priorCentre);
  }
  result.recovered = !(priorCentre == predicted.pose);
  return priorCentre;
}

// Steps 2 and 3 of the header: τ_j = p(z | m, x_j) · p(x_j | prior) on the (2k+1)³ lattice
// around the match x̂ and its moments: log η, and the mean and covariance of the offsets
// from x̂ (world axes; m, rad).
struct LatticeMoments {
  double logEta = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

LatticeMoments latticeMoments(const LikelihoodField& field,
                              const std::vector<Eigen::Vector2f>& endpoints, const Pose2& match,
                              const Pose2& priorCentre, const Eigen::Vector2d& sigmas,
                              const RbpfOptions& o) {
  const int k = o.sampleHalfSteps;
  std::vector<std::pair<Eigen::Vector3d, double>> samples;
  samples.reserve(static_cast<std::size_t>((2 * k + 1) * (2 * k + 1) * (2 * k + 1)));
  std::vector<double> logZ;  // log p(z | m, x_j) in the lattice's (i, j, l) order
  field.latticeLogLikelihoods(endpoints, match, k, o.sampleStepXY, o.sampleStepTheta,
                              o.match.beamStride, logZ);
  double maxLog = -1e300;
  for (int i = -k; i <= k; ++i) {
    for (int j = -k; j <= k; ++j) {
      for (int l = -k; l <= k; ++l) {
        const Eigen::Vector3d offset(i * o.sampleStepXY, j * o.sampleStepXY, l * o.sampleStepTheta);
        const Pose2 x{match.x + offset.x(), match.y + offset.y(), match.theta + offset.z()};
        const double logTau = logZ[samples.size()] + logPrior(x, priorCentre, sigmas);
        samples.emplace_back(offset, logTau);
        maxLog = std::max(maxLog, logTau);
      }
    }
  }
  LatticeMoments m;
  double eta = 0.0;
  for (auto& [offset, logTau] : samples) {
    logTau = std::exp(logTau - maxLog);  // now τ_j / max τ
    eta += logTau;
    m.mean += logTau * offset;
  }
  m.mean /= eta;
  for (const auto& [offset, tau] : samples) {
    const Eigen::Vector3d d = offset - m.mean;
    m.covariance += tau * d * d.transpose();
  }
  m.covariance /= eta;
  m.logEta = maxLog + std::log(eta);
  return m;
}

}  // namespace

Eigen::Vector2d odometrySigmas(const Pose2& u, const RbpfOptions& o) {
  const double t = std::hypot(u.x, u.y), r = std::abs(wrapAngle(u.theta));
  const MotionOptions& m = o.motion;  // GMapping's linear model (rbpf_options.h)
  return {m.alpha3 * t + m.alpha4 * r + m.sigmaX, m.alpha2 * t + m.alpha1 * r + m.sigmaTheta};
}

Eigen::Vector3d matchPrior(const Eigen::Vector2d& sigmas, const RbpfOptions& o, double scale) {
  return o.matchPriorGain * scale * odometryPrior(sigmas.x(), sigmas.y(), o.sigma);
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
  RefinedMatch match;
  const Pose2 priorCentre =
      matchWithRecovery(field, endpoints, {predicted, sigmas}, matchPrior(sigmas, o, priorScale), o,
                        revisit, match, result);
  if (!match.ok) {
    result.pose = sampleOdometry(predicted, sigmas, random);
    result.mean = predicted;
    result.logEta = field.logLikelihood(endpoints, result.pose, stride);
    return result;
  }
  const bool residual = o.adaptivePrior && !result.recovered;
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();  // at x̂, computed once when needed
  if (residual || o.hessianCovariance)
    information = scanInformation(field, endpoints, match.pose, stride);
  if (residual)
    result.strongResidual = strongAxisResidual(information, match.pose, predicted, sigmas.x());
  const LatticeMoments lattice =
      latticeMoments(field, endpoints, match.pose, priorCentre, sigmas, o);
  Eigen::Matrix3d covariance = lattice.covariance;
  if (o.hessianCovariance) covariance = laplaceCovariance(information, sigmas);
  covariance(0, 0) += o.minSigmaXY * o.minSigmaXY;
  covariance(1, 1) += o.minSigmaXY * o.minSigmaXY;
  covariance(2, 2) += o.minSigmaTheta * o.minSigmaTheta;
  const Eigen::Vector3d mu =
      Eigen::Vector3d(match.pose.x, match.pose.y, match.pose.theta) + lattice.mean;
  result.pose = sampleGaussian(mu, covariance, random);
  result.mean = {mu.x(), mu.y(), wrapAngle(mu.z())};
  result.logEta = lattice.logEta;
  result.matched = true;
  result.covariance = covariance;
  return result;
}

}  // namespace pfslam
