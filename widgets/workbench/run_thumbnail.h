#pragma once
// The map thumbnail of a finished run for the Runs panel: the final grid and every
// engine's trajectory (no particles, scan, legend or bars), rendered offscreen with a
// scene of its own (never the live view's), as PNG bytes.
#include <QByteArray>

#include "workbench/finished_run.h"

namespace pfslam {

struct GroundTruth;

constexpr int kRunThumbnailWidth = 240, kRunThumbnailHeight = 180;  // pixels

// Empty when the run has no snapshot to draw.
QByteArray renderRunThumbnail(const FinishedRun& run, std::shared_ptr<const GroundTruth> truth);

}  // namespace pfslam
