#include "workbench/figure_exporter.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "bridge/vtk_view_widget.h"
#include "common/error.h"
#include "scene/charts.h"
#include "scene/engine_labels.h"
#include "scene/figure_export.h"
#include "scene/map_figure.h"
#include "scene/map_scene.h"
#include "scene/offscreen_render.h"
#include "workbench/map_view.h"

namespace pfslam {

namespace {

// Figure text in points, scaled to the figure's DPI (10 pt at 150 dpi = 21 px), so a
// 1600 × 1200 figure printed at its DPI reads like a paper figure.
constexpr double kFigureFontPt = 10.0;

int figureFontPixels(const FigureRequest& request) {
  return pfslam::figureFontPixels(kFigureFontPt,
                                  request.format == FigureFormat::Png ? request.dpi : 96.0);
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

// The world box the live view shows (metres): its camera over its (half) viewport.
Bounds2 shownBox(const MapView& view) {
  vtkCamera* camera = view.camera();
  double f[3];
  camera->GetFocalPoint(f);
  const VtkViewWidget* widget = view.viewWidget();
  double aspect = static_cast<double>(std::max(1, widget->width())) / std::max(1, widget->height());
  if (view.layout() == MapLayout::SideBySide) aspect *= 0.5;
  const double halfH = camera->GetParallelScale(), halfW = halfH * aspect;
  return {f[0] - halfW, f[0] + halfW, f[1] - halfH, f[1] + halfH};
}

void exportMapFigure(const MapView& view, const FigureRequest& request, const std::string& title) {
  MapScene primary;
  MapScene compared;
  primary.fitOnFirstData = false;
  compared.fitOnFirstData = false;
  SceneOptions options = view.sceneOptions();
  options.fontSize = figureFontPixels(request);
  primary.setOptions(options);
  compared.setOptions(options);
  MapFigureStyle style;
  style.title = title;
  style.dpi = request.format == FigureFormat::Png ? request.dpi : 96.0;
  style.fontPoints = kFigureFontPt;
  style.view = shownBox(view);  // the part of the map shown in the window
  std::vector<MapFigurePanel> panels;
  if (view.layout() == MapLayout::SideBySide) {
    compared.update(view.comparedInput());
    primary.update(view.primaryInput());
    const RunFramePtr frame = view.frame();
    panels = {{&compared,
               frame && frame->compared ? engineLabel(frame->compared->engine) : "Dead reckoning"},
              {&primary,
               frame && frame->primary ? engineLabel(frame->primary->engine) : "Particle filter"}};
  } else {
    primary.update(view.overlayInput());
    panels = {{&primary, ""}};
  }
  primary.setRunOverlays(view.runOverlays());  // runs A and B, as in the window
  if (request.width < 16 || request.height < 16)
    throw Error(request.target.string() + ": figure size must be at least 16×16 pixels");
  const MapFigure figure(std::move(panels), style, request.width, request.height);
  writeRenderers(figure.renderers(), request);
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
