#pragma once
// ParticleFilter<State>: the filter skeleton both particle engines run ("pf" over poses,
// "rbpf" over pose + map + path), written once (MRPT's single executeOn over particle
// types is the model):
//  - weights in log space: weigh(i, log L) multiplies w_i by the likelihood L;
//  - normalise(): log-sum-exp normalisation, then the best particle is the one with the
//    largest weight;
//  - resampleIfDue(): selective resampling (reports 000: when N_eff = 1/Σw² falls below
//    filter.resampleRatio · N; Grisetti et al., IEEE T-RO 2007 §IV) with the resampler
//    the options choose (filter/resampler.h), drawn from the random stream
//    (seed, step, N) — beyond every particle's own (seed, step, i) — and keep-the-best:
//    the best particle's first copy stays best, so the trajectory stays continuous.
// The engines own what differs: how a particle moves and what its likelihood is; the
// update-after-motion rule is filter/motion_gate.h.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "filter/filter_options.h"
#include "filter/particle_set.h"
#include "filter/resampler.h"

namespace pfslam {

// What a resampling decision found: N_eff before resampling and whether it resampled.
struct ResampleOutcome {
  double neff = 0.0;
  bool resampled = false;
};

template <class State>
class ParticleFilter {
 public:
  ParticleFilter(const FilterOptions& options, std::uint64_t seed)
      : options_(options), seed_(seed) {}

  // filter.particles copies of `initial`, equal weights; particle 0 is the best.
  void reset(const State& initial) {
    set_ = ParticleSet<State>(options_.particles, initial);
    best_ = 0;
  }

  std::size_t size() const { return set_.size(); }
  std::vector<State>& states() { return set_.states(); }
  const std::vector<State>& states() const { return set_.states(); }
  const ParticleSet<State>& set() const { return set_; }
  std::size_t bestIndex() const { return best_; }
  const State& best() const { return set_.states()[best_]; }

  // w_i ← w_i · exp(logLikelihood). Safe to call in parallel for distinct i.
  void weigh(std::size_t i, double logLikelihood) { set_.logWeights()[i] += logLikelihood; }
  // Normalises the weights (Σ w = 1) and makes the largest-weight particle the best.
  void normalise() {
    set_.normalise();
    best_ = set_.bestIndex();
  }
  std::vector<double> weights() const { return set_.weights(); }
  double effectiveSampleSize() const { return set_.effectiveSampleSize(); }

  // Resamples when N_eff < resampleRatio · N (filter step `step` seeds the draw).
  ResampleOutcome resampleIfDue(std::size_t step) {
    const std::vector<double> w = set_.weights();
    ResampleOutcome outcome{pfslam::effectiveSampleSize(w), false};
    if (outcome.neff >= options_.resampleRatio * static_cast<double>(set_.size())) return outcome;
    RandomStream random(seed_, step, set_.size());
    resampleIndices(w, set_.size(), options_.resampler, random, drawn_);
    best_ = firstDrawOf(drawn_, best_);
    set_.select(drawn_);
    outcome.resampled = true;
    return outcome;
  }

 private:
  FilterOptions options_;
  std::uint64_t seed_;
  ParticleSet<State> set_;
  std::size_t best_ = 0;
  std::vector<std::size_t> drawn_;
};

}  // namespace pfslam
