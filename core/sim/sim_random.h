#pragma once
// SimRandom: a small, portable, seedable random stream for the simulator over the
// project's SplitMix64 stream (common/split_mix64.h: SplitMix64 bits, 53-bit uniforms,
// Box–Muller normals), so a seed gives bit-identical data with any standard library.
// Independent streams derive from (seed, stream id).
#include <cstdint>

#include "common/split_mix64.h"

namespace pfslam::sim {

class SimRandom {
 public:
  // A stream for `seed`; distinct `stream` ids give statistically independent streams.
  explicit SimRandom(std::uint64_t seed, std::uint64_t stream = 0)
      : bits_(mix(seed ^ mix(stream + 0x632be59bd9b4e019ULL))) {}

  std::uint64_t nextBits() { return bits_.next(); }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return bits_.uniform(); }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [lo, hi].
  int uniformInt(int lo, int hi) {
    return lo + static_cast<int>(uniform() * static_cast<double>(hi - lo + 1));
  }
  bool chance(double p) { return uniform() < p; }
  // Standard normal N(0, 1), Box–Muller (both values used in turn).
  double normal() { return bits_.gaussian(); }
  double normal(double sigma) { return sigma * normal(); }

  // SplitMix64 finaliser.
  static std::uint64_t mix(std::uint64_t z) { return splitMix64Mix(z); }

 private:
  SplitMix64Stream bits_;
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
