#pragma once
// Bresenham's line algorithm (Bresenham 1965, "Algorithm for computer control of a
// digital plotter"), all octants: visits the grid cells of the segment from (x0, y0)
// to (x1, y1), both ends included, in order from the start.
#include <cstdlib>

namespace pfslam {

template <class Visit>
void bresenhamLine(int x0, int y0, int x1, int y1, Visit&& visit) {
  const int dx = std::abs(x1 - x0);
  const int dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1;
  const int sy = y0 < y1 ? 1 : -1;
  int error = dx + dy;
  for (;;) {
    visit(x0, y0);
    if (x0 == x1 && y0 == y1) return;
    const int e2 = 2 * error;
    if (e2 >= dy) {
      error += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      error += dx;
      y0 += sy;
    }
  }
}

}  // namespace pfslam
