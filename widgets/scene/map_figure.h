#pragma once
// A map figure laid out like a paper figure (issue 15): each map panel in a frame with
// axes in metres (ticks and labels outside the frame, every 1, 2 or 5 × 10^k m), a
// caption over each panel, the figure title above, and the legend and the particle
// weight colour bar in a column right of the panels — nothing drawn over the map. Text
// sizes are in points and scale with the DPI (pixels = points × dpi / 72), so a
// 1600 × 1200 figure at 150 dpi prints like a figure set at 10 pt. The panels' world
// boxes keep the maps' aspect ratio (1 m is as long along x as along y); panels side by
// side share one scale.
//
// The figure owns a frame renderer (white background, the axes, text, legend and bar)
// and drives the panels' MapScene renderers (viewport and camera); render with
// renderToImage(renderers()) or writeVectorFigure(renderers()).
#include <memory>
#include <string>
#include <vector>

#include "scene/map_scene.h"

class vtkRenderer;

namespace pfslam {

struct MapFigurePanel {
  MapScene* scene = nullptr;  // holds its data; its options, viewport and camera are set here
  std::string caption;        // over the panel ("Particle filter"); may be empty
};

struct MapFigureStyle {
  std::string title;         // over the figure; may be empty
  double dpi = 150.0;        // pixels per inch of the figure
  double fontPoints = 10.0;  // body text (ticks, legend); titles 1.25 ×
  // World box shown in every panel (metres); empty = all panels' data.
  Bounds2 view;
};

// Pixel rectangle, origin at the bottom left (VTK display coordinates).
struct PixelRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
  bool overlaps(const PixelRect& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
};

// Text height in pixels for `points` at `dpi`.
int figureFontPixels(double points, double dpi);

class MapFigure {
 public:
  MapFigure(std::vector<MapFigurePanel> panels, const MapFigureStyle& style, int width, int height);
  ~MapFigure();
  MapFigure(const MapFigure&) = delete;
  MapFigure& operator=(const MapFigure&) = delete;

  // The frame renderer first, then the panels' (draw order).
  std::vector<vtkRenderer*> renderers() const;
  // Where things went (pixels): the map panels, the legend box, the colour bar (empty
  // when no particle cloud is drawn), the tick labels' boxes.
  const std::vector<PixelRect>& panelRects() const;
  PixelRect legendRect() const;
  PixelRect colourBarRect() const;
  const std::vector<PixelRect>& labelRects() const;
  // The world box every panel shows (metres), and the x tick values.
  Bounds2 worldBox() const;
  const std::vector<double>& xTicks() const;
  int fontPixels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Tick values every 1, 2 or 5 × 10^k inside [lo, hi], about `count` of them.
std::vector<double> niceTicks(double lo, double hi, int count);

}  // namespace pfslam
