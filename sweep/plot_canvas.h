#pragma once
// A small 2-D drawing surface with two back ends from the same drawing calls: SVG text
// and a PNG raster (OpenCV), so every sweep figure is written in both formats without
// Qt or VTK. Coordinates are pixels, origin top left, y down; colours are RGB.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace pfslam::sweep {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

class PlotCanvas {
 public:
  virtual ~PlotCanvas() = default;
  virtual void line(double x0, double y0, double x1, double y1, Rgb c, double width = 1.0) = 0;
  virtual void rect(double x, double y, double w, double h, Rgb fill) = 0;
  virtual void circle(double x, double y, double radius, Rgb fill) = 0;
  // Text with its baseline at y; anchor 0 = left, 1 = centre, 2 = right.
  virtual void text(double x, double y, const std::string& s, double size, int anchor = 0,
                    Rgb c = {}) = 0;
  // Writes the figure atomically.
  virtual void save(const std::filesystem::path& file) const = 0;
};

std::unique_ptr<PlotCanvas> makeSvgCanvas(int width, int height);
std::unique_ptr<PlotCanvas> makePngCanvas(int width, int height);

}  // namespace pfslam::sweep
