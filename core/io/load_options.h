#pragma once
// Applies the loader-independent LoadOptions (beam decimation, max range, time range)
// to a freshly loaded dataset. Every loader calls it last.
#include "data/dataset.h"
#include "io/loader.h"

namespace pfslam {

// Throws DataError for invalid options (decimation < 1, non-positive max range,
// empty time range).
void applyLoadOptions(Dataset& dataset, const LoadOptions& options);

// Validates options before loading (same rules as above), naming the option.
void validateLoadOptions(const LoadOptions& options);

}  // namespace pfslam
