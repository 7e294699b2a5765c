#include "filter/filter_options.h"

namespace pfslam {

const OptionTable<FilterOptions>& filterOptionTable() {
  static const OptionTable<FilterOptions> table = [] {
    OptionTable<FilterOptions> t;
    t.add("particles", &FilterOptions::particles, "particles",
          closedRange(1, FilterOptions::kMaxParticles),
          "Number of particles N; each step costs proportionally more");
    t.add("resampleRatio", &FilterOptions::resampleRatio, "× N", closedRange(0, 1),
          "Resample when N_eff = 1/Σw² falls below this fraction of N (0 = never, 1 = always)");
    t.choice("resampler", &FilterOptions::resampler, {"stratified", "systematic", "multinomial"},
             "How particles are redrawn in proportion to their weights (stratified and "
             "systematic: one uniform per stratum)");
    t.add("estimateRadius", &FilterOptions::estimateRadius, "m", closedRange(0, 10),
          "The pose reported (trajectory, texture map): the weighted mean of the particles "
          "within this distance of the best one (0 = the best particle); the occupancy map "
          "is integrated at the best particle");
    t.add("skipStationary", &FilterOptions::skipStationary, "", unbounded(),
          "Do not match, weigh or resample on a scan when the odometry reported no motion "
          "since the previous one");
    return t;
  }();
  return table;
}

nlohmann::json toJson(const FilterOptions& o) {
  return filterOptionTable().toJson(o);
}

}  // namespace pfslam
