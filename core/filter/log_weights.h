#pragma once
// Operations on a particle filter's log weights (log w_i, natural logarithm), written
// once for every particle type (filter/particle_set.h). Weights are kept as logarithms
// so that the product of many likelihoods never underflows; normalising subtracts
// log Σ exp(log w) computed by log-sum-exp (the largest term factored out).
#include <cstddef>
#include <vector>

namespace pfslam {

// log Σ_i exp(logWeights_i); -infinity for an empty vector.
double logSumExp(const std::vector<double>& logWeights);
// log w_i ← log w_i − log Σ exp(log w), so that Σ exp(log w) = 1.
void normaliseLogWeights(std::vector<double>& logWeights);
// Linear weights exp(log w_i − log Σ exp(log w)): normalised whatever the input's offset.
std::vector<double> normalisedWeights(const std::vector<double>& logWeights);
// Index of the largest log weight (the lowest index among ties); 0 for an empty vector.
std::size_t largestIndex(const std::vector<double>& logWeights);
// Effective sample size N_eff = 1 / Σ w² of normalised linear weights w (0 if Σ w² = 0).
double effectiveSampleSize(const std::vector<double>& weights);

}  // namespace pfslam
