#include "scene/run_figures.h"

#include <algorithm>

#include <vtkRenderer.h>

#include "common/error.h"
#include "scene/charts.h"
#include "scene/engine_labels.h"
#include "scene/figure_export.h"
#include "scene/map_figure.h"
#include "scene/map_scene.h"
#include "scene/offscreen_render.h"

namespace pfslam {
namespace {

int fontPixels(const FigureOptions& options) {
  return figureFontPixels(options.fontPoints, options.dpi);
}

SceneOptions figureSceneOptions(const FigureOptions& options) {
  SceneOptions s;
  s.fontSize = fontPixels(options);
  // Line widths and points scale with the DPI as the text does (3 px at 150 dpi).
  const double scale = options.dpi / 150.0;
  s.trajectoryWidth = std::max(1.5, 3.0 * scale);
  s.scanPointSize = std::max(2.0, 4.0 * scale);
  return s;
}

// The map scene of the main figure: PF as primary, DR as secondary (or DR alone).
void setUpMapScene(MapScene& scene, const RunFigureInputs& in, const FigureOptions& options) {
  scene.setOptions(figureSceneOptions(options));
  SceneInput input;
  input.primary = in.primary ? in.primary : in.compared;
  input.secondary = in.primary ? in.compared : nullptr;
  input.groundTruth = in.groundTruth;
  scene.update(input);
}

MapFigureStyle figureStyle(const FigureOptions& options, std::string title) {
  MapFigureStyle style;
  style.title = std::move(title);
  style.dpi = options.dpi;
  style.fontPoints = options.fontPoints;
  return style;
}

std::string mapTitle(const RunFigureInputs& in) {
  if (in.primary && in.compared)
    return "Map of " + engineLabel(in.primary->engine) + ", with " +
           engineLabel(in.compared->engine);
  const SnapshotPtr shown = in.primary ? in.primary : in.compared;
  return shown ? "Map of " + engineLabel(shown->engine) : "Map";
}

ChartFigure& styled(ChartFigure& chart, const FigureOptions& options) {
  chart.setFontSize(fontPixels(options));
  return chart;
}

}  // namespace

cv::Mat renderMapFigure(const RunFigureInputs& in, const FigureOptions& options) {
  MapScene scene;
  setUpMapScene(scene, in, options);
  const MapFigure figure({{&scene, ""}}, figureStyle(options, mapTitle(in)), options.width,
                         options.height);
  return renderToImage(figure.renderers(), options.width, options.height);
}

cv::Mat renderComparisonFigure(const RunFigureInputs& in, const FigureOptions& options) {
  if (!in.primary || !in.compared)
    throw Error("the comparison figure needs both engines' runs (primary and compared)");
  MapScene left, right;
  SceneOptions s = figureSceneOptions(options);
  s.showParticles = false;  // same content on both sides: map, trajectory, scan, robot
  for (MapScene* scene : {&left, &right}) scene->setOptions(s);
  SceneInput dr, pf;
  dr.primary = in.compared;
  pf.primary = in.primary;
  dr.groundTruth = pf.groundTruth = in.groundTruth;
  left.update(dr);
  right.update(pf);
  // Same world box and scale on both sides (MapFigure), one legend beside them.
  const MapFigure figure(
      {{&left, engineLabel(in.compared->engine)}, {&right, engineLabel(in.primary->engine)}},
      figureStyle(options, "Side by side: " + engineLabel(in.compared->engine) + " and " +
                               engineLabel(in.primary->engine)),
      2 * options.width, options.height);
  return renderToImage(figure.renderers(), 2 * options.width, options.height);
}

cv::Mat renderNeffFigure(const RunHistory& history, const FigureOptions& options) {
  ChartFigure chart;
  buildNeffChart(styled(chart, options), history);
  return renderToImage(chart, options.width, options.height * 2 / 3);
}

cv::Mat renderTimingFigure(const RunHistory& history, const FigureOptions& options) {
  ChartFigure chart;
  buildTimingChart(styled(chart, options), history);
  return renderToImage(chart, options.width, options.height * 2 / 3);
}

cv::Mat renderErrorFigure(const RunFigureInputs& in, const FigureOptions& options) {
  ChartFigure chart;
  buildErrorChart(styled(chart, options), {in.primaryHistory, in.comparedHistory});
  return renderToImage(chart, options.width, options.height * 2 / 3);
}

std::vector<std::filesystem::path> writeRunFigures(const std::filesystem::path& folder,
                                                   const RunFigureInputs& in,
                                                   const FigureOptions& options) {
  std::vector<std::filesystem::path> written;
  auto png = [&](const cv::Mat& image, const char* name) {
    writePng(image, folder / name, options.dpi);
    written.push_back(folder / name);
  };
  if (in.primary || in.compared) {
    png(renderMapFigure(in, options), "map.png");
    if (options.vector) {
      MapScene scene;
      setUpMapScene(scene, in, options);
      const MapFigure figure({{&scene, ""}}, figureStyle(options, mapTitle(in)), options.width,
                             options.height);
      for (auto [format, name] :
           {std::pair{VectorFormat::Svg, "map.svg"}, {VectorFormat::Pdf, "map.pdf"}}) {
        writeVectorFigure(figure.renderers(), options.width, options.height, format, folder / name);
        written.push_back(folder / name);
      }
    }
  }
  if (in.primary && in.compared) png(renderComparisonFigure(in, options), "comparison.png");
  const RunHistory* main = in.primaryHistory ? in.primaryHistory : in.comparedHistory;
  if (main && !main->entries.empty()) {
    png(renderNeffFigure(*main, options), "neff.png");
    png(renderTimingFigure(*main, options), "timing.png");
  }
  if ((in.primaryHistory && in.primaryHistory->hasErrors()) ||
      (in.comparedHistory && in.comparedHistory->hasErrors()))
    png(renderErrorFigure(in, options), "error.png");
  return written;
}

}  // namespace pfslam
