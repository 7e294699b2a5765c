#pragma once
// SimRandom: a small, portable, seedable random stream for the simulator. The bits come
// from SplitMix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014); normals use the Box–Muller transform. Unlike the
// std:: distributions, every value is specified here, so a seed gives bit-identical
// data with any standard library. Independent streams derive from (seed, stream id).
#include <cmath>
#include <cstdint>
#include <numbers>

namespace pfslam::sim {

class SimRandom {
 public:
  // A stream for `seed`; distinct `stream` ids give statistically independent streams.
  explicit SimRandom(std::uint64_t seed, std::uint64_t stream = 0)
      : state_(mix(seed ^ mix(stream + 0x632be59bd9b4e019ULL))) {}

  std::uint64_t nextBits() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return mix(state_);
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(nextBits() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi].
  int uniformInt(int lo, int hi) {
    return lo + static_cast<int>(uniform() * static_cast<double>(hi - lo + 1));
  }
  bool chance(double p) { return uniform() < p; }
  // Standard normal N(0, 1), Box–Muller (both values used in turn).
  double normal() {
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
  double normal(double sigma) { return sigma * normal(); }

  // SplitMix64 finaliser.
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

// Stream ids used by the simulator (one per random process, so that changing one
// sensor's noise never changes another's).
enum class SimStream : std::uint64_t {
  Layout = 1,
  Floor,
  Trajectory,
  Wheels,
  Gyro,
  Accelerometer,
  Lidar,
  Kinect,
  Timing,
};

inline SimRandom makeStream(std::uint64_t seed, SimStream s, std::uint64_t sub = 0) {
  return SimRandom(seed, (static_cast<std::uint64_t>(s) << 40) ^ sub);
}

}  // namespace pfslam::sim
