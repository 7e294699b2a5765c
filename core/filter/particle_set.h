#pragma once
// ParticleSet: poses with log weights (MRPT style: the container apart from the filter
// algorithm). Weights are kept as logarithms so products of many likelihoods never
// underflow; normalise() makes Σ exp(logWeight) = 1.
#include <cstddef>
#include <vector>

#include "geometry/pose2.h"

namespace pfslam {

class ParticleSet {
 public:
  ParticleSet() = default;
  // n particles at `pose` with equal weights.
  ParticleSet(std::size_t n, const Pose2& pose);

  std::size_t size() const { return poses_.size(); }
  std::vector<Pose2>& poses() { return poses_; }
  const std::vector<Pose2>& poses() const { return poses_; }
  std::vector<double>& logWeights() { return logWeights_; }
  const std::vector<double>& logWeights() const { return logWeights_; }

  // Subtracts log Σ exp(logWeight) (log-sum-exp) from every log weight.
  void normalise();
  // Normalised linear weights (call after normalise()).
  std::vector<double> weights() const;
  // Effective sample size 1 / Σ w² of the normalised weights.
  double effectiveSampleSize() const;
  // Index of the largest weight (the lowest index among ties).
  std::size_t bestIndex() const;
  // Replaces the set by the particles at `indices`, with equal weights.
  void select(const std::vector<std::size_t>& indices);

 private:
  std::vector<Pose2> poses_;
  std::vector<double> logWeights_;
  std::vector<Pose2> scratch_;
};

// 1 / Σ w² for normalised weights w.
double effectiveSampleSize(const std::vector<double>& weights);

}  // namespace pfslam
