#include "filter/particle_set.h"

#include <algorithm>
#include <cmath>

namespace pfslam {

ParticleSet::ParticleSet(std::size_t n, const Pose2& pose)
    : poses_(n, pose),
      logWeights_(n, -std::log(static_cast<double>(std::max<std::size_t>(n, 1)))) {}

void ParticleSet::normalise() {
  if (logWeights_.empty()) return;
  const double m = *std::max_element(logWeights_.begin(), logWeights_.end());
  double sum = 0.0;
  for (double lw : logWeights_) sum += std::exp(lw - m);
  const double logSum = m + std::log(sum);
  for (double& lw : logWeights_) lw -= logSum;
}

std::vector<double> ParticleSet::weights() const {
  std::vector<double> w(logWeights_.size());
  std::transform(logWeights_.begin(), logWeights_.end(), w.begin(),
                 [](double lw) { return std::exp(lw); });
  return w;
}

double ParticleSet::effectiveSampleSize() const {
  double sumSq = 0.0;
  for (double lw : logWeights_) sumSq += std::exp(2.0 * lw);
  return sumSq > 0.0 ? 1.0 / sumSq : 0.0;
}

std::size_t ParticleSet::bestIndex() const {
  return static_cast<std::size_t>(std::max_element(logWeights_.begin(), logWeights_.end()) -
                                  logWeights_.begin());
}

void ParticleSet::select(const std::vector<std::size_t>& indices) {
  scratch_.resize(indices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) scratch_[i] = poses_[indices[i]];
  poses_.swap(scratch_);
  logWeights_.assign(indices.size(),
                     -std::log(static_cast<double>(std::max<std::size_t>(indices.size(), 1))));
}

double effectiveSampleSize(const std::vector<double>& weights) {
  double sumSq = 0.0;
  for (double w : weights) sumSq += w * w;
  return sumSq > 0.0 ? 1.0 / sumSq : 0.0;
}

}  // namespace pfslam
