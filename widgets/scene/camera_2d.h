#pragma once
// 2D navigation of a parallel-projection camera looking down -z (map views and the
// bridge widget): pan by a pixel offset, zoom about a pixel, fit a world box.
// Pixel coordinates: origin at the bottom-left of the renderer's viewport, y up.
class vtkRenderer;

namespace pfslam {

struct Bounds2;

// Sets a parallel top-down camera showing `bounds` (metres) with `margin` (fraction
// of the larger side) around it, for a viewport of `viewportWidth` × `viewportHeight`
// pixels.
void fitCamera2d(vtkRenderer* renderer, const Bounds2& bounds, int viewportWidth,
                 int viewportHeight, double margin = 0.04);

// Moves the camera so that the world follows the mouse by (dx, dy) pixels.
void panCamera2d(vtkRenderer* renderer, double dxPixels, double dyPixels, int viewportHeight);

// Zooms by `factor` (> 1 zooms in) keeping the world point under pixel (px, py) fixed.
void zoomCamera2d(vtkRenderer* renderer, double factor, double px, double py, int viewportWidth,
                  int viewportHeight);

// World point (metres) under pixel (px, py).
void pixelToWorld2d(vtkRenderer* renderer, double px, double py, int viewportWidth,
                    int viewportHeight, double& x, double& y);

}  // namespace pfslam
