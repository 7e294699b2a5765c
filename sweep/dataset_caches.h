#pragma once
// Simulated datasets of a sweep built once (DESIGN.md, Sweeps): a `demo:SEED` or
// `sim:SCENARIO:SEED` dataset is a world ray-cast in memory, about 4 s of CPU for the
// demo, more than the filter of a short run. The first process of a sweep that needs it
// (a local sweep, or any Slurm array task) writes it to DIR/datasets/<name>.pfds
// (io/dataset_cache.h: the records bit for bit) while holding an flock on
// DIR/datasets/<name>.lock; the others wait for the lock and find the file. The write is
// atomic (temporary file, then rename), so a process killed while building leaves no
// partial cache, and the runs load the cache instead of building the world: the same
// records, so the same results as a run of `pfslam run demo:SEED` itself.
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/sweep_plan.h"

namespace pfslam::sweep {

// Whether `source` is built in memory by openDataset (demo, demo:SEED, sim:...).
bool isSimulatedSource(const std::string& source);

// DIR/datasets/<source with ':' as '-'>.pfds, e.g. datasets/demo-1.pfds.
std::filesystem::path datasetCachePath(const SweepLayout& layout, const std::string& source);

// Builds the cache of every simulated source among `runs` that has none yet (the world is
// built in a child process, so this process starts no threads) and returns `runs` with
// those sources replaced by their cache files. Throws Error naming the source when a
// build fails.
std::vector<SweepRun> withDatasetCaches(const std::vector<SweepRun>& runs,
                                        const SweepLayout& layout);

}  // namespace pfslam::sweep
