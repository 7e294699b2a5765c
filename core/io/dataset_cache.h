#pragma once
// Dataset cache: a Dataset written to one binary file exactly as it is in memory (every
// double and float bit, every in-memory image), so a simulated dataset that costs seconds
// of ray casting to build (the demo world `demo:SEED`, a stress scenario
// `sim:SCENARIO:SEED`) is built once and loaded by each run of a sweep in milliseconds,
// giving bit-identical records and so bit-identical results.
//
// Layout (`.pfds`): the magic "PFSLAMDS", a u32 format version, then the fields in
// declaration order (strings and arrays length-prefixed with u64, numbers in the host's
// native little-endian layout: a cache is written and read on the same kind of machine,
// it is not an exchange format). RGB-D images come last, each frame's pair prefixed with
// its byte size, so a reader with a time window skips the frames it would drop.
#include <filesystem>
#include <string>

#include "io/loader.h"

namespace pfslam {

inline constexpr const char* kDatasetCacheExtension = ".pfds";

// Writes `dataset` to `file` atomically (temporary sibling, then rename). Throws Error
// when the file cannot be written.
void writeDatasetCache(const Dataset& dataset, const std::filesystem::path& file);

// Reads a cache written by writeDatasetCache and applies `options` (load_options.h) as
// every loader does; images of RGB-D frames outside the time window are not read.
// Throws DataError naming the file when it is not a cache, has another version, or is
// truncated.
Dataset readDatasetCache(const std::filesystem::path& file, const LoadOptions& options = {});

// Whether `path` is a regular file starting with the cache's magic (of any version).
bool isDatasetCache(const std::filesystem::path& path);
// Whether `path` is a cache of this version (readDatasetCache reads it; a sweep rebuilds
// a cache of another version).
bool isCurrentDatasetCache(const std::filesystem::path& path);

// The cache as a loader of the registry (`pfslam run DIR/datasets/demo-1.pfds`). The
// dataset keeps the format, name and source path it was built with (e.g. "sim",
// "sim-demo", "sim:seed=1"), so presets and reports are those of the original.
class DatasetCacheLoader : public Loader {
 public:
  std::string name() const override { return "cache"; }
  int canRead(const std::string& path) const override;
  Dataset load(const std::string& path, const LoadOptions& options, const ProgressFn& progress,
               std::stop_token stop) const override;
};

}  // namespace pfslam
