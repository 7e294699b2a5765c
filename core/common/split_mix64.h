#pragma once
// SplitMix64 (Steele, Lea, Flood: "Fast splittable pseudorandom number generators",
// OOPSLA 2014) and a small random stream over it, shared by the filter's per-particle
// streams (filter/random_stream.h) and the simulator's (sim/sim_random.h). Every value
// is specified here: uniforms take the top 53 bits, normals use the Box–Muller
// transform, so a seed gives bit-identical numbers with any standard library (unlike
// the std:: distributions).
#include <cmath>
#include <cstdint>
#include <numbers>

namespace pfslam {

// The SplitMix64 increment (2^64 / golden ratio).
inline constexpr std::uint64_t kSplitMix64Gamma = 0x9E3779B97F4A7C15ULL;

// The SplitMix64 output function (a 64-bit finaliser, MurmurHash3-like).
inline std::uint64_t splitMix64Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// One SplitMix64 output step: advances `state` and returns a well-mixed 64-bit value.
inline std::uint64_t splitMix64(std::uint64_t& state) {
  return splitMix64Mix(state += kSplitMix64Gamma);
}

// A SplitMix64 sequence from a given state, with uniform and normal draws.
class SplitMix64Stream {
 public:
  explicit SplitMix64Stream(std::uint64_t state) : state_(state) {}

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
