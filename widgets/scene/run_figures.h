#pragma once
// The figures of one run, rendered headless with the same scene and chart code as the
// GUI (used by `pfslam run --figures` and the baseline tests):
//   map.png (+ .svg, .pdf)  grid, trajectories (PF, DR, ground truth), scan, particles,
//                           robot; axes in metres, title, legend and weight colour bar
//                           beside the map (scene/map_figure.h)
//   comparison.png          dead reckoning beside the particle filter, same scale and axes
//   neff.png                N_eff over time, resampling steps marked
//   timing.png              wall time per scan and phase
//   error.png               position error against ground truth (simulated runs)
#include <filesystem>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "data/dataset.h"
#include "slam/run_history.h"
#include "slam/snapshot.h"

namespace pfslam {

struct RunFigureInputs {
  SnapshotPtr primary;                             // may be null
  SnapshotPtr compared;                            // may be null
  std::shared_ptr<const GroundTruth> groundTruth;  // may be null
  const RunHistory* primaryHistory = nullptr;
  const RunHistory* comparedHistory = nullptr;
};

struct FigureOptions {
  int width = 1600;  // pixels (the comparison figure is twice as wide)
  int height = 1200;
  double dpi = 150.0;        // written into the PNGs
  double fontPoints = 10.0;  // text size; pixels = points × dpi / 72 (21 px at 150 dpi)
  bool vector = true;        // also write map.svg and map.pdf
};

cv::Mat renderMapFigure(const RunFigureInputs& in, const FigureOptions& options);
cv::Mat renderComparisonFigure(const RunFigureInputs& in, const FigureOptions& options);
cv::Mat renderNeffFigure(const RunHistory& history, const FigureOptions& options);
cv::Mat renderTimingFigure(const RunHistory& history, const FigureOptions& options);
cv::Mat renderErrorFigure(const RunFigureInputs& in, const FigureOptions& options);

// Writes every figure the inputs allow into `folder`; returns the files written.
std::vector<std::filesystem::path> writeRunFigures(const std::filesystem::path& folder,
                                                   const RunFigureInputs& in,
                                                   const FigureOptions& options = {});

}  // namespace pfslam
