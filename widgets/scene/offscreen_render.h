#pragma once
// Headless rendering of scenes and charts (f3d style renderToImage): a vtkRenderWindow
// with offscreen rendering on. On Linux this needs an X server (tests and the CLI run
// under xvfb-run when no display is present).
#include <vector>

#include <opencv2/core.hpp>

class vtkRenderer;

namespace pfslam {

class MapScene;
class ChartFigure;

// Renders `renderers` (each with its own viewport, drawn in order) into a
// width × height frame. Returns CV_8UC3 in RGB order, row 0 at the TOP of the image.
// The renderers are detached from the offscreen window before returning.
cv::Mat renderToImage(const std::vector<vtkRenderer*>& renderers, int width, int height);
cv::Mat renderToImage(MapScene& scene, int width, int height);
cv::Mat renderToImage(ChartFigure& chart, int width, int height);

}  // namespace pfslam
