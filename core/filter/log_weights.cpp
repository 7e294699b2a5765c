#include "filter/log_weights.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pfslam {

double logSumExp(const std::vector<double>& logWeights) {
  if (logWeights.empty()) return -std::numeric_limits<double>::infinity();
  const double m = *std::max_element(logWeights.begin(), logWeights.end());
  double sum = 0.0;
  for (double lw : logWeights) sum += std::exp(lw - m);
  return m + std::log(sum);
}

void normaliseLogWeights(std::vector<double>& logWeights) {
  if (logWeights.empty()) return;
  const double logSum = logSumExp(logWeights);
  for (double& lw : logWeights) lw -= logSum;
}

std::vector<double> normalisedWeights(const std::vector<double>& logWeights) {
  std::vector<double> w(logWeights.size());
  if (logWeights.empty()) return w;
  const double logSum = logSumExp(logWeights);
  std::transform(logWeights.begin(), logWeights.end(), w.begin(),
                 [logSum](double lw) { return std::exp(lw - logSum); });
  return w;
}

std::size_t largestIndex(const std::vector<double>& logWeights) {
  if (logWeights.empty()) return 0;
  return static_cast<std::size_t>(std::max_element(logWeights.begin(), logWeights.end()) -
                                  logWeights.begin());
}

double effectiveSampleSize(const std::vector<double>& weights) {
  double sumSq = 0.0;
  for (double w : weights) sumSq += w * w;
  return sumSq > 0.0 ? 1.0 / sumSq : 0.0;
}

}  // namespace pfslam
