#pragma once
// SimLoader: the built-in simulator as a registered dataset loader (DESIGN.md, Loaders).
// It reads names, not files: "demo" / "demo:SEED" (the demo world, sim/demo_dataset.h;
// SEED an unsigned integer, default 1) and "sim:SCENARIO" / "sim:SCENARIO:SEED" (a stress
// scenario, sim/scenario.h: the records the CARMEN log of `pfslam sim --scenario` holds,
// in memory, scored by its ground truth). A file or folder of the same name wins.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "io/loader.h"

namespace pfslam {

class SimLoader final : public Loader {
 public:
  std::string name() const override { return "sim"; }
  // 100 for a demo/sim name that is not an existing path, else 0.
  int canRead(const std::string& path) const override;
  // Throws DataError naming the dataset for a malformed seed or an unknown scenario
  // (listing the known ones).
  Dataset load(const std::string& path, const LoadOptions& options, const ProgressFn& progress,
               std::stop_token stop) const override;
};

// "demo" → 1, "demo:SEED" → SEED; nullopt for a name that does not start with "demo".
// Throws DataError when SEED is not an unsigned integer.
std::optional<std::uint64_t> demoSeedOf(const std::string& name);

// "sim:NAME" → (NAME, 1), "sim:NAME:SEED" → (NAME, SEED); nullopt for a name that does
// not start with "sim:". Throws DataError when SEED is not an unsigned integer. The
// scenario name itself is not checked (sim::checkScenarioName does).
std::optional<std::pair<std::string, std::uint64_t>> scenarioOf(const std::string& name);

}  // namespace pfslam
