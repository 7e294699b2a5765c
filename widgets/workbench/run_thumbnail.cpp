#include "workbench/run_thumbnail.h"

#include "scene/figure_export.h"
#include "scene/map_scene.h"
#include "scene/offscreen_render.h"

namespace pfslam {

QByteArray renderRunThumbnail(const FinishedRun& run, std::shared_ptr<const GroundTruth> truth) {
  if (!run.primary && !run.compared) return {};
  MapScene scene;
  SceneOptions options;
  options.showParticles = false;
  options.showScan = false;
  options.showLegend = false;
  options.showScaleBar = false;
  options.showWeightBar = false;
  options.trajectoryWidth = 1.5;
  options.robotSize = 0.0;
  options.showRobot = false;
  scene.setOptions(options);
  SceneInput input;
  input.primary = run.primary ? run.primary : run.compared;
  input.secondary = run.primary ? run.compared : nullptr;
  input.groundTruth = std::move(truth);
  scene.update(input);
  scene.fitCamera();
  const std::vector<unsigned char> png =
      encodePng(renderToImage(scene, kRunThumbnailWidth, kRunThumbnailHeight), 96.0);
  return QByteArray(reinterpret_cast<const char*>(png.data()), static_cast<qsizetype>(png.size()));
}

}  // namespace pfslam
