#include "scene/run_figures.h"

#include <vtkRenderer.h>

#include "common/error.h"
#include "scene/charts.h"
#include "scene/figure_export.h"
#include "scene/map_scene.h"
#include "scene/offscreen_render.h"

namespace pfslam {
namespace {

SceneOptions figureSceneOptions(const FigureOptions& options) {
  SceneOptions s;
  s.fontSize = options.fontSize;
  s.trajectoryWidth = 3.0;
  s.scanPointSize = 4.0;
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
  scene.fitCamera();
}

ChartFigure& styled(ChartFigure& chart, const FigureOptions& options) {
  chart.setFontSize(options.fontSize);
  return chart;
}

}  // namespace

cv::Mat renderMapFigure(const RunFigureInputs& in, const FigureOptions& options) {
  MapScene scene;
  setUpMapScene(scene, in, options);
  return renderToImage(scene, options.width, options.height);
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
  left.setTitle("Dead reckoning");
  right.setTitle("Particle filter");
  // Same world box on both sides, so that the scale bars agree.
  Bounds2 bounds = left.dataBounds();
  bounds.include(right.dataBounds());
  left.fitCamera(bounds);
  right.fitCamera(bounds);
  left.renderer()->SetViewport(0.0, 0.0, 0.5, 1.0);
  right.renderer()->SetViewport(0.5, 0.0, 1.0, 1.0);
  return renderToImage({left.renderer(), right.renderer()}, 2 * options.width, options.height);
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
      for (auto [format, name] :
           {std::pair{VectorFormat::Svg, "map.svg"}, {VectorFormat::Pdf, "map.pdf"}}) {
        writeVectorFigure({scene.renderer()}, options.width, options.height, format, folder / name);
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
