#pragma once
// Applies the loader-independent LoadOptions (beam decimation, max range, time range)
// to a freshly loaded dataset. Every loader calls it last.
#include <optional>
#include <utility>

#include "data/dataset.h"
#include "io/loader.h"

namespace pfslam {

// Throws DataError for invalid options (decimation < 1, non-positive max range,
// empty time range).
void applyLoadOptions(Dataset& dataset, const LoadOptions& options);

// The absolute time window [t0, t1] of `options` on `dataset`'s clock (the relative range
// offset by dataset.startTime()), or nullopt when the options keep every record. A
// record is kept when t0 <= t <= t1.
std::optional<std::pair<double, double>> timeWindow(const Dataset& dataset,
                                                    const LoadOptions& options);

// Drops the records of every stream outside [t0, t1] (absolute dataset time, seconds).
// Throws DataError when that leaves a dataset that had scans without any.
void keepTimeWindow(Dataset& dataset, double t0, double t1);

// Validates options before loading (same rules as above), naming the option.
void validateLoadOptions(const LoadOptions& options);

}  // namespace pfslam
