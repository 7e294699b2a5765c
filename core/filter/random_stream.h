#pragma once
// Counter-based random streams (DESIGN.md, Threading): the stream of particle `index`
// at filter step `step` is seeded by hashing (seed, step, index) with SplitMix64
// (common/split_mix64.h), so a seeded run draws the same numbers whatever the number of
// threads or the order in which particles are processed. Gaussians use the Box–Muller
// transform so the values do not depend on the standard library's distributions.
#include <cstdint>

#include "common/split_mix64.h"

namespace pfslam {

// The seed of the stream for (seed, step, index).
inline std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t step, std::uint64_t index) {
  std::uint64_t s = seed;
  std::uint64_t h = splitMix64(s);
  s = h ^ step;
  h = splitMix64(s);
  s = h ^ index;
  return splitMix64(s);
}

// A small PRNG (SplitMix64 sequence) for one stream: next(), uniform() in [0, 1),
// gaussian() N(0, 1).
class RandomStream : public SplitMix64Stream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t step, std::uint64_t index)
      : SplitMix64Stream(streamSeed(seed, step, index)) {}
};

}  // namespace pfslam
