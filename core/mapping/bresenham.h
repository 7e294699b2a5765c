#pragma once
// Bresenham's line algorithm (Bresenham 1965, "Algorithm for computer control of a
// digital plotter"), all octants: visits the grid cells of the segment from (x0, y0)
// to (x1, y1), both ends included, in order from the start.
#include <cstdlib>

namespace pfslam {

// One step of the line at a time: (x, y) is the current cell; step() moves to the next.
struct BresenhamStepper {
  BresenhamStepper(int x0, int y0, int x1, int y1)
      : x(x0),
        y(y0),
        dx(std::abs(x1 - x0)),
        dy(-std::abs(y1 - y0)),
        sx(x0 < x1 ? 1 : -1),
        sy(y0 < y1 ? 1 : -1),
        error(dx + dy) {}
  void step() {
    const int e2 = 2 * error;
    if (e2 >= dy) {
      error += dy;
      x += sx;
    }
    if (e2 <= dx) {
      error += dx;
      y += sy;
    }
  }
  int x, y;
  int dx, dy, sx, sy, error;
};

template <class Visit>
void bresenhamLine(int x0, int y0, int x1, int y1, Visit&& visit) {
  BresenhamStepper line(x0, y0, x1, y1);
  for (;;) {
    visit(line.x, line.y);
    if (line.x == x1 && line.y == y1) return;
    line.step();
  }
}

}  // namespace pfslam
