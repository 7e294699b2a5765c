#pragma once
// The registry of every dataset source the apps offer — io's file loaders (CARMEN,
// ECE276A, THOR, KAIST) and the simulator (sim/sim_loader.h: demo[:SEED],
// sim:SCENARIO[:SEED]) registered like them — and openDataset(), the single entry
// point for apps (DESIGN.md, Loaders). Above io and sim so neither depends on the other.
#include <stop_token>
#include <string>

#include "io/loader.h"
#include "io/loader_registry.h"

namespace pfslam {

// The registry (created once, thread-safe).
const LoaderRegistry& builtinLoaders();

// Opens a dataset file or folder, the simulated demo ("demo", "demo:SEED") or a stress
// scenario ("sim:SCENARIO", "sim:SCENARIO:SEED") with the loader that scores it highest.
// Throws DataError naming the path when it does not exist, no loader can read it, or a
// simulated dataset's seed or scenario is malformed; Cancelled on stop or progress false.
Dataset openDataset(const std::string& pathOrName, const LoadOptions& options = {},
                    ProgressFn progress = {}, std::stop_token stop = {});

}  // namespace pfslam
