#include "filter/filter_options.h"

#include "common/json_fields.h"

namespace pfslam {

void parseFilterOptions(JsonFields& f, FilterOptions& o) {
  f.read("particles", o.particles);
  f.read("resampleRatio", o.resampleRatio);
  f.readEnum("resampler", o.resampler,
             {{"stratified", ResampleMethod::Stratified},
              {"systematic", ResampleMethod::Systematic},
              {"multinomial", ResampleMethod::Multinomial}});
  f.requireRange("particles", static_cast<double>(o.particles), 1, FilterOptions::kMaxParticles);
  if (!(o.resampleRatio >= 0.0 && o.resampleRatio <= 1.0))
    f.fail("resampleRatio", "expected a value in [0, 1]");
}

nlohmann::json toJson(const FilterOptions& o) {
  static const char* names[] = {"stratified", "systematic", "multinomial"};
  return {{"particles", o.particles},
          {"resampleRatio", o.resampleRatio},
          {"resampler", names[static_cast<int>(o.resampler)]}};
}

}  // namespace pfslam
