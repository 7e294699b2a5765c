#pragma once
// MemoryEstimate: the memory a run will need, computed from the options and the loaded
// dataset before any engine allocates, so an impossible setting (a billion particles, a
// 0.1 mm grid) is refused with the option that drives it instead of ending in the OOM
// killer or std::bad_alloc. An order-of-magnitude model, not an accounting: per engine
//   grid:       cells × 9 B (pf) or 4 B (dr), cells = (initialSize / resolution)², as
//               if the whole initial area were mapped: pf's tiles hold 8.8 B per cell
//               (float log-odds, a uint8 count and two uint8 rasters with their halo),
//               dead reckoning's the float log-odds alone (GridRasters::None); snapshots
//               share the tiles (copy-on-write), so they add nothing at the end of a
//               run. How far the grid will grow is not known before the run, and a tile
//               that cannot be allocated is a ResourceError naming the grid
//               (occupancy_grid.cpp);
//   particles:  N × 160 B (pose, weight, match, resample buffer, snapshot copy);
//   rbpf maps:  side max(initialSize, 2·maxUrange);
//               shared tiles of the whole map (5 B per cell) + N × (the chunk table,
//               16 B per 256×256 cells, + the tiles one scan writes, 5 KiB each, and
//               their chunks, 1.3 KiB each);
//   history:    scans × 200 B (trajectory + snapshot copy + step record);
// plus the dataset's ranges already in memory (4 B per beam).
#include <cstddef>
#include <string>
#include <vector>

#include "data/dataset.h"
#include "slam/slam_options.h"

namespace pfslam {

struct MemoryItem {
  std::string what;    // "pf grid (400 × 400 cells)"
  std::string option;  // the option that drives it, e.g. "mapping.resolution"; "" for data
  double bytes = 0.0;  // double: a billion particles × 160 B must not overflow
};

struct MemoryEstimate {
  std::vector<MemoryItem> items;
  double totalBytes() const;
  // The largest item (the one to change); items must not be empty.
  const MemoryItem& driving() const;
};

// Estimate for running `engines` ("pf", "dr", "rbpf") with `options` over `dataset`.
MemoryEstimate estimateRunMemory(const SlamOptions& options,
                                 const std::vector<std::string>& engines, const Dataset& dataset);

// "2.1 GB", "340 MB", "12 kB" (decimal units).
std::string formatBytes(double bytes);

// Half of the physical memory (the default --max-memory); 0 when unknown.
double defaultMemoryLimit();
// Parses "4G", "512M", "2.5GB", "1000000" (bytes; k/M/G/T decimal, Ki/Mi/Gi/Ti binary).
// Throws ConfigError naming `what` for anything else.
double parseByteSize(const std::string& text, const std::string& what);

}  // namespace pfslam
