#include "sim/sim_loader.h"

#include <filesystem>
#include <string_view>

#include "common/error.h"
#include "io/load_options.h"
#include "io/text_tokens.h"
#include "sim/demo_dataset.h"
#include "sim/scenario.h"

namespace pfslam {

std::optional<std::uint64_t> demoSeedOf(const std::string& name) {
  if (name == "demo") return 1;
  if (!name.starts_with("demo:")) return std::nullopt;
  std::uint64_t seed = 0;
  if (!parseInteger(std::string_view(name).substr(5), seed)) {
    throw DataError("dataset '" + name + "': expected demo:SEED with SEED an unsigned integer");
  }
  return seed;
}

std::optional<std::pair<std::string, std::uint64_t>> scenarioOf(const std::string& name) {
  if (!name.starts_with("sim:")) return std::nullopt;
  const std::string rest = name.substr(4);
  const auto colon = rest.find(':');
  std::uint64_t seed = 1;
  if (colon != std::string::npos && !parseInteger(std::string_view(rest).substr(colon + 1), seed)) {
    throw DataError("dataset '" + name + "': expected sim:SCENARIO[:SEED] with SEED an " +
                    "unsigned integer");
  }
  return std::pair{rest.substr(0, colon), seed};
}

int SimLoader::canRead(const std::string& path) const {
  const bool named = path == "demo" || path.starts_with("demo:") || path.starts_with("sim:");
  std::error_code ec;
  return named && !std::filesystem::exists(path, ec) ? 100 : 0;
}

namespace {

Dataset simulate(const std::string& name) {
  if (const auto seed = demoSeedOf(name)) return sim::makeDemoDataset(*seed);
  const auto scenario = scenarioOf(name);
  try {
    return sim::makeScenarioDataset(scenario->first, scenario->second);
  } catch (const ConfigError& e) {
    throw DataError("dataset '" + name + "': " + e.what());
  }
}

}  // namespace

Dataset SimLoader::load(const std::string& path, const LoadOptions& options,
                        const ProgressFn& progress, std::stop_token stop) const {
  validateLoadOptions(options);
  if (!reportProgress(progress, stop, 0, 1)) throw Cancelled();
  Dataset d = simulate(path);
  applyLoadOptions(d, options);
  reportProgress(progress, stop, 1, 1);
  return d;
}

}  // namespace pfslam
