#include "scene/camera_2d.h"

#include <algorithm>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include "scene/map_scene.h"

namespace pfslam {
namespace {

// The camera stands this far above the map (metres), looking down -z; the map's
// layers lie within z ∈ [0, 1].
constexpr double kCameraHeight = 100.0;

}  // namespace

void fitCamera2d(vtkRenderer* renderer, const Bounds2& bounds, int viewportWidth,
                 int viewportHeight, double margin) {
  Bounds2 b = bounds;
  if (b.empty()) b = Bounds2{-5.0, 5.0, -5.0, 5.0};
  const double cx = 0.5 * (b.xmin + b.xmax), cy = 0.5 * (b.ymin + b.ymax);
  const double aspect = viewportHeight > 0 && viewportWidth > 0
                            ? static_cast<double>(viewportWidth) / viewportHeight
                            : 1.0;
  const double halfW = std::max(0.5 * (b.xmax - b.xmin), 0.5);
  const double halfH = std::max(0.5 * (b.ymax - b.ymin), 0.5);
  const double extent = std::max(halfW, halfH);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(cx, cy, 0.0);
  camera->SetPosition(cx, cy, kCameraHeight);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(std::max(halfH, halfW / aspect) + margin * extent);
  camera->SetClippingRange(0.5 * kCameraHeight, 2.0 * kCameraHeight);
}

void panCamera2d(vtkRenderer* renderer, double dxPixels, double dyPixels, int viewportHeight) {
  if (viewportHeight <= 0) return;
  vtkCamera* camera = renderer->GetActiveCamera();
  const double metresPerPixel = 2.0 * camera->GetParallelScale() / viewportHeight;
  double f[3], p[3];
  camera->GetFocalPoint(f);
  camera->GetPosition(p);
  const double dx = -dxPixels * metresPerPixel, dy = -dyPixels * metresPerPixel;
  camera->SetFocalPoint(f[0] + dx, f[1] + dy, f[2]);
  camera->SetPosition(p[0] + dx, p[1] + dy, p[2]);
}

void pixelToWorld2d(vtkRenderer* renderer, double px, double py, int viewportWidth,
                    int viewportHeight, double& x, double& y) {
  vtkCamera* camera = renderer->GetActiveCamera();
  const double metresPerPixel =
      viewportHeight > 0 ? 2.0 * camera->GetParallelScale() / viewportHeight : 0.0;
  double f[3];
  camera->GetFocalPoint(f);
  x = f[0] + (px - 0.5 * viewportWidth) * metresPerPixel;
  y = f[1] + (py - 0.5 * viewportHeight) * metresPerPixel;
}

void zoomCamera2d(vtkRenderer* renderer, double factor, double px, double py, int viewportWidth,
                  int viewportHeight) {
  if (factor <= 0.0 || viewportHeight <= 0) return;
  double wx = 0.0, wy = 0.0;
  pixelToWorld2d(renderer, px, py, viewportWidth, viewportHeight, wx, wy);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetParallelScale(camera->GetParallelScale() / factor);
  // Keep (wx, wy) under the same pixel: move the focal point towards it.
  double f[3], p[3];
  camera->GetFocalPoint(f);
  camera->GetPosition(p);
  const double s = 1.0 - 1.0 / factor;
  const double dx = (wx - f[0]) * s, dy = (wy - f[1]) * s;
  camera->SetFocalPoint(f[0] + dx, f[1] + dy, f[2]);
  camera->SetPosition(p[0] + dx, p[1] + dy, p[2]);
}

}  // namespace pfslam
