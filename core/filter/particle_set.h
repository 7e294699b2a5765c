#pragma once
// ParticleSet<State>: particle states with log weights, the container apart from the
// filter algorithm (MRPT style: one container over particle types). "pf" holds poses
// (ParticleSet<Pose2>); "rbpf" holds a pose, a map and a path per particle
// (slam/rbpf_particle.h). The weight arithmetic is filter/log_weights.h, written once.
#include <cmath>
#include <cstddef>
#include <vector>

#include "filter/log_weights.h"

namespace pfslam {

template <class State>
class ParticleSet {
 public:
  ParticleSet() = default;
  // n copies of `initial` with equal weights 1/n.
  ParticleSet(std::size_t n, const State& initial)
      : states_(n, initial), logWeights_(n, equalLogWeight(n)) {}

  std::size_t size() const { return states_.size(); }
  std::vector<State>& states() { return states_; }
  const std::vector<State>& states() const { return states_; }
  std::vector<double>& logWeights() { return logWeights_; }
  const std::vector<double>& logWeights() const { return logWeights_; }

  // Subtracts log Σ exp(log w) (log-sum-exp) from every log weight.
  void normalise() { normaliseLogWeights(logWeights_); }
  // Normalised linear weights (Σ = 1 whether or not normalise() was called).
  std::vector<double> weights() const { return normalisedWeights(logWeights_); }
  // N_eff = 1 / Σ w² of the normalised weights.
  double effectiveSampleSize() const { return pfslam::effectiveSampleSize(weights()); }
  // Index of the largest weight (the lowest index among ties).
  std::size_t bestIndex() const { return largestIndex(logWeights_); }
  // Replaces the set by copies of the particles at `indices`, with equal weights. The
  // old states are released at once (rbpf's copy-on-write maps must not stay shared
  // with particles that no longer exist).
  void select(const std::vector<std::size_t>& indices) {
    scratch_.clear();
    scratch_.reserve(indices.size());
    for (std::size_t i : indices) scratch_.push_back(states_[i]);
    states_.swap(scratch_);
    scratch_.clear();
    logWeights_.assign(indices.size(), equalLogWeight(indices.size()));
  }

 private:
  static double equalLogWeight(std::size_t n) {
    return -std::log(static_cast<double>(n > 0 ? n : 1));
  }

  std::vector<State> states_;
  std::vector<double> logWeights_;
  std::vector<State> scratch_;
};

}  // namespace pfslam
