#include "observation/scan_refiner.h"

#include <cmath>

#include <Eigen/Cholesky>

namespace pfslam {
namespace {

double priorCost(const Pose2& pose, const Pose2& guess, const Eigen::Vector3d& prior) {
  const double dx = pose.x - guess.x, dy = pose.y - guess.y, dt = pose.theta - guess.theta;
  return prior.x() * dx * dx + prior.y() * dy * dy + prior.z() * dt * dt;
}

// Σ r_i² at `pose` (metres²) over every stride-th endpoint, plus the prior's cost.
double squaredResiduals(const LikelihoodField& field, const std::vector<Eigen::Vector2f>& body,
                        const Pose2& pose, int stride, const Pose2& guess,
                        const Eigen::Vector3d& prior) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  double sum = priorCost(pose, guess, prior);
  for (std::size_t i = 0; i < body.size(); i += static_cast<std::size_t>(stride)) {
    const auto& p = body[i];
    const double d = field.distance(pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y());
    sum += d * d;
  }
  return sum;
}

// The best pose of the correlative lattice around `guess`.
Pose2 correlativeSearch(const LikelihoodField& field, const std::vector<Eigen::Vector2f>& body,
                        const Pose2& guess, const ScanRefinerOptions& o,
                        const Eigen::Vector3d& prior) {
  Pose2 best = guess;
  double bestCost = squaredResiduals(field, body, guess, o.beamStride, guess, prior);
  std::vector<Eigen::Vector2d> rotated;
  for (int j = -o.searchYawHalfSteps; j <= o.searchYawHalfSteps; ++j) {
    const double theta = guess.theta + j * o.searchYawStep;
    const double c = std::cos(theta), s = std::sin(theta);
    rotated.clear();
    for (std::size_t i = 0; i < body.size(); i += static_cast<std::size_t>(o.beamStride)) {
      const auto& p = body[i];
      rotated.emplace_back(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    }
    for (int dy = -o.searchHalfCells; dy <= o.searchHalfCells; ++dy) {
      for (int dx = -o.searchHalfCells; dx <= o.searchHalfCells; ++dx) {
        if (j == 0 && dx == 0 && dy == 0) continue;
        const double x = guess.x + dx * o.searchStep, y = guess.y + dy * o.searchStep;
        double cost = priorCost({x, y, theta}, guess, prior);
        for (const auto& q : rotated) {
          const double d = field.distance(x + q.x(), y + q.y());
          cost += d * d;
          if (cost >= bestCost) break;
        }
        if (cost < bestCost) {
          bestCost = cost;
          best = {x, y, theta};
        }
      }
    }
  }
  return best;
}

}  // namespace

Eigen::Vector3d odometryPrior(double sigmaXY, double sigmaTheta, double sigma) {
  const double s2 = sigma * sigma;
  return {s2 / (sigmaXY * sigmaXY), s2 / (sigmaXY * sigmaXY), s2 / (sigmaTheta * sigmaTheta)};
}

Eigen::Matrix3d scanInformation(const LikelihoodField& field,
                                const std::vector<Eigen::Vector2f>& body, const Pose2& pose,
                                int stride) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  Eigen::Vector2d grad;
  for (std::size_t i = 0; i < body.size(); i += static_cast<std::size_t>(stride)) {
    const auto& p = body[i];
    const double rx = c * p.x() - s * p.y(), ry = s * p.x() + c * p.y();
    field.distance(pose.x + rx, pose.y + ry, grad);
    const Eigen::Vector3d j(grad.x(), grad.y(), -grad.x() * ry + grad.y() * rx);
    h.noalias() += j * j.transpose();
  }
  return h / (field.sigma() * field.sigma());
}

Pose2 gaussNewtonRefine(const LikelihoodField& field, const std::vector<Eigen::Vector2f>& body,
                        const Pose2& start, int stride, int iterations, const Pose2& guess,
                        const Eigen::Vector3d& prior) {
  Pose2 pose = start;
  double cost = squaredResiduals(field, body, pose, stride, guess, prior);
  double lambda = 1e-3;
  for (int it = 0; it < iterations; ++it) {
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    Eigen::Vector2d grad;
    for (std::size_t i = 0; i < body.size(); i += static_cast<std::size_t>(stride)) {
      const auto& p = body[i];
      const double rx = c * p.x() - s * p.y(), ry = s * p.x() + c * p.y();
      const double r = field.distance(pose.x + rx, pose.y + ry, grad);
      // ∂(R p + t)/∂θ = (−ry, rx).
      const Eigen::Vector3d j(grad.x(), grad.y(), -grad.x() * ry + grad.y() * rx);
      h.noalias() += j * j.transpose();
      g.noalias() += j * r;
    }
    h.diagonal() += prior;
    g += prior.cwiseProduct(
        Eigen::Vector3d(pose.x - guess.x, pose.y - guess.y, pose.theta - guess.theta));
    if (h.trace() <= 0.0) break;  // no endpoint near an occupied cell: nothing to pull
    bool improved = false;
    for (int tries = 0; tries < 4 && !improved; ++tries) {
      Eigen::Matrix3d damped = h;
      damped.diagonal() *= 1.0 + lambda;
      damped.diagonal().array() += 1e-9;
      const Eigen::Vector3d step = -damped.ldlt().solve(g);
      const Pose2 next{pose.x + step.x(), pose.y + step.y(), pose.theta + step.z()};
      const double nextCost = squaredResiduals(field, body, next, stride, guess, prior);
      if (nextCost < cost) {
        improved = true;
        const bool converged = step.head<2>().norm() < 1e-4 && std::abs(step.z()) < 1e-4;
        pose = next;
        cost = nextCost;
        lambda = std::max(1e-6, lambda * 0.3);
        if (converged) return pose;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  return pose;
}

RefinedMatch refineScan(const LikelihoodField& field, const std::vector<Eigen::Vector2f>& body,
                        const Pose2& guess, const ScanRefinerOptions& o,
                        const Eigen::Vector3d& prior) {
  RefinedMatch m;
  m.pose = guess;
  if (body.empty()) return m;
  const Pose2 coarse = correlativeSearch(field, body, guess, o, prior);
  m.pose = gaussNewtonRefine(field, body, coarse, o.beamStride, o.iterations, guess, prior);
  int matched = 0;
  m.logLikelihood = field.logLikelihood(body, m.pose, o.beamStride, &matched);
  const std::size_t used =
      (body.size() + o.beamStride - 1) / static_cast<std::size_t>(o.beamStride);
  m.matchedFraction = static_cast<double>(matched) / static_cast<double>(used);
  m.ok = m.matchedFraction >= o.minMatchedFraction;
  return m;
}

}  // namespace pfslam
