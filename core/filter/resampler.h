#pragma once
// Resampling of a weighted particle set (Douc, Cappé, Moulines: "Comparison of
// resampling schemes for particle filtering", ISPA 2005):
//  - multinomial: n independent draws from the weights;
//  - stratified: one uniform draw in each of the n strata [k/n, (k+1)/n);
//  - systematic: one uniform offset u/n shared by all strata (k + u)/n.
// Stratified and systematic keep every particle of weight ≥ 1/n at least once and
// draw each particle at most ⌈n·w⌉ times (report 000).
#include <cstddef>
#include <vector>

#include "filter/filter_options.h"
#include "filter/random_stream.h"

namespace pfslam {

// Indices (ascending) of the n particles drawn from normalised `weights`.
void resampleIndices(const std::vector<double>& weights, std::size_t n, ResampleMethod method,
                     RandomStream& random, std::vector<std::size_t>& out);

// Position in `drawn` of the first copy of particle `index` (0 if it was not drawn).
std::size_t firstDrawOf(const std::vector<std::size_t>& drawn, std::size_t index);

}  // namespace pfslam
