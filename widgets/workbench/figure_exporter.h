#pragma once
// Figure export of the workbench (File → Export figure): the map view as shown (its
// layout, layers and camera) or one of the plots, as PNG (pixel size and DPI chosen)
// or SVG/PDF through scene's GL2PS export. Each export renders its own scene offscreen
// from the same data, so the GUI's view is never detached. Files are written
// atomically by scene's writers; errors throw pfslam::Error naming the file.
#include <filesystem>
#include <string>

#include "plots/plots_panel.h"
#include "slam/run_history.h"
#include "slam/snapshot.h"

namespace pfslam {

class MapView;

enum class FigureFormat { Png, Svg, Pdf };
enum class FigureSource { MapView, Neff, Weights, Timing, Error };

struct FigureRequest {
  FigureSource source = FigureSource::MapView;
  FigureFormat format = FigureFormat::Png;
  int width = 1600;  // pixels
  int height = 1200;
  double dpi = 150.0;  // PNG only: recorded in the file's pHYs chunk
  std::filesystem::path target;
};

// The format implied by a file name's extension (.png, .svg, .pdf), or `fallback`.
FigureFormat formatForPath(const std::filesystem::path& path, FigureFormat fallback);

// `title`: over the map (e.g. the dataset and engines); may be empty.
void exportMapFigure(const MapView& view, const FigureRequest& request,
                     const std::string& title = {});
void exportChartFigure(const FigureRequest& request, const RunHistory& pf, const RunHistory& dr,
                       const SnapshotPtr& snapshot);

}  // namespace pfslam
