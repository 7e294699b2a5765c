#pragma once
// Counter-based random streams (DESIGN.md, Threading): the stream of particle `index`
// at filter step `step` is seeded by hashing (seed, step, index) with SplitMix64
// (Steele, Lea, Flood: "Fast splittable pseudorandom number generators", OOPSLA 2014),
// so a seeded run draws the same numbers whatever the number of threads or the order in
// which particles are processed. Gaussians use the Box–Muller transform so the values
// do not depend on the standard library's distribution implementation.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace pfslam {

// One SplitMix64 output step: advances `state` and returns a well-mixed 64-bit value.
inline std::uint64_t splitMix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// The seed of the stream for (seed, step, index).
inline std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t step, std::uint64_t index) {
  std::uint64_t s = seed;
  std::uint64_t h = splitMix64(s);
  s = h ^ step;
  h = splitMix64(s);
  s = h ^ index;
  return splitMix64(s);
}

// A small PRNG (SplitMix64 sequence) for one stream.
class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t step, std::uint64_t index)
      : state_(streamSeed(seed, step, index)) {}

  std::uint64_t next() { return splitMix64(state_); }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Standard normal N(0, 1) (Box–Muller; the second value is kept for the next call).
  double gaussian() {
    if (hasSpare_) {
      hasSpare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * std::numbers::pi * u2);
    hasSpare_ = true;
    return r * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::uint64_t state_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

}  // namespace pfslam
