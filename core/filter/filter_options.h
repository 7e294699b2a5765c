#pragma once
// Particle filter options: population size and resampling policy (reports 000–004:
// resample when N_eff falls below a fraction of N).
#include <cstddef>

#include "common/option_schema.h"

namespace pfslam {

enum class ResampleMethod { Stratified, Systematic, Multinomial };

struct FilterOptions {
  // Hard bound 1 … kMaxParticles (the GUI's range; 100,000 poses are ~16 MB).
  static constexpr double kMaxParticles = 100000;
  std::size_t particles = 100;
  // Resample when N_eff < resampleRatio · N (report 000: 40 %).
  double resampleRatio = 0.4;
  ResampleMethod resampler = ResampleMethod::Stratified;
  // The pose "pf" reports (filter/local_mean.h): the weighted mean of the particles
  // within estimateRadius metres of the largest-weight one; 0 = that particle (the
  // reports' method). The occupancy map is integrated at that particle either way. Not
  // used by "rbpf", whose estimate is its best particle's path.
  double estimateRadius = 0.0;
  // "pf": a scan after no motion (every odometry increment since the previous scan
  // below motion.stationaryTranslation and stationaryRotation) is not matched, weighed
  // or resampled on, as GMapping processes a scan only once the robot has moved
  // (Grisetti, Stachniss, Burgard, IEEE T-RO 2007). Matching the same view again and
  // again while the robot stands moves the cloud by the matcher's bias at every scan
  // (the frontier drag of observation/shift_degeneracy.h) and resamples it down to a
  // few particles; frozen odometry, e.g. MIT CSAIL's four scans without an increment
  // before a 0.5 m / 85° one, is also "no motion". false = every scan (the reports').
  bool skipStationary = false;
};

// The schema rows of FilterOptions (keys relative to the "filter" object).
const OptionTable<FilterOptions>& filterOptionTable();
nlohmann::json toJson(const FilterOptions& options);

}  // namespace pfslam
