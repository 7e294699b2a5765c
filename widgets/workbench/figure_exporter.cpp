#include "workbench/figure_exporter.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "common/error.h"
#include "scene/charts.h"
#include "scene/engine_labels.h"
#include "scene/figure_export.h"
#include "scene/map_scene.h"
#include "scene/offscreen_render.h"
#include "workbench/map_view.h"

namespace pfslam {

namespace {

// Figure text in points, scaled to the figure's DPI (10 pt at 150 dpi = 21 px), so a
// 1600 × 1200 figure printed at its DPI reads like a paper figure.
constexpr double kFigureFontPt = 10.0;

int figureFontPixels(const FigureRequest& request) {
  const double dpi = request.format == FigureFormat::Png ? request.dpi : 96.0;
  return std::max(8, static_cast<int>(std::lround(kFigureFontPt * dpi / 72.0)));
}

void writeRenderers(const std::vector<vtkRenderer*>& renderers, const FigureRequest& request) {
  if (request.width < 16 || request.height < 16)
    throw Error(request.target.string() + ": figure size must be at least 16×16 pixels");
  if (request.format == FigureFormat::Png) {
    writePng(renderToImage(renderers, request.width, request.height), request.target, request.dpi);
  } else {
    writeVectorFigure(renderers, request.width, request.height,
                      request.format == FigureFormat::Svg ? VectorFormat::Svg : VectorFormat::Pdf,
                      request.target);
  }
}

}  // namespace

FigureFormat formatForPath(const std::filesystem::path& path, FigureFormat fallback) {
  const std::string ext = path.extension().string();
  if (ext == ".png" || ext == ".PNG") return FigureFormat::Png;
  if (ext == ".svg" || ext == ".SVG") return FigureFormat::Svg;
  if (ext == ".pdf" || ext == ".PDF") return FigureFormat::Pdf;
  return fallback;
}

void exportMapFigure(const MapView& view, const FigureRequest& request) {
  MapScene primary;
  MapScene compared;
  primary.fitOnFirstData = false;
  compared.fitOnFirstData = false;
  SceneOptions options = view.sceneOptions();
  options.fontSize = figureFontPixels(request);
  primary.setOptions(options);
  compared.setOptions(options);
  std::vector<vtkRenderer*> renderers;
  if (view.layout() == MapLayout::SideBySide) {
    compared.update(view.comparedInput());
    primary.update(view.primaryInput());
    const RunFramePtr frame = view.frame();
    compared.setTitle(frame && frame->compared ? engineLabel(frame->compared->engine)
                                               : "Dead reckoning");
    primary.setTitle(frame && frame->primary ? engineLabel(frame->primary->engine)
                                             : "Particle filter");
    compared.renderer()->SetViewport(0.0, 0.0, 0.5, 1.0);
    primary.renderer()->SetViewport(0.5, 0.0, 1.0, 1.0);
    compared.renderer()->SetActiveCamera(primary.renderer()->GetActiveCamera());
    renderers = {compared.renderer(), primary.renderer()};
  } else {
    primary.update(view.overlayInput());
    renderers = {primary.renderer()};
  }
  // The camera as shown in the window (pan and zoom kept).
  primary.renderer()->GetActiveCamera()->DeepCopy(view.camera());
  writeRenderers(renderers, request);
}

void exportChartFigure(const FigureRequest& request, const RunHistory& pf, const RunHistory& dr,
                       const SnapshotPtr& snapshot) {
  ChartFigure figure;
  figure.setFontSize(figureFontPixels(request));
  figure.setLogScaleY(true);
  switch (request.source) {
    case FigureSource::Neff:
      buildNeffChart(figure, pf);
      break;
    case FigureSource::Weights:
      if (!snapshot) throw Error(request.target.string() + ": no particle weights to plot yet");
      buildWeightHistogram(figure, *snapshot);
      break;
    case FigureSource::Timing:
      buildTimingChart(figure, pf);
      break;
    case FigureSource::Error:
      buildErrorChart(figure, {&pf, &dr});
      break;
    case FigureSource::MapView:
      throw Error("exportChartFigure: the map view is not a chart");
  }
  writeRenderers({figure.renderer()}, request);
}

}  // namespace pfslam
