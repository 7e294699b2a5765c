#include "scene/offscreen_render.h"

#include <cstring>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include "common/error.h"
#include "scene/charts.h"
#include "scene/detail/offscreen_window.h"
#include "scene/map_scene.h"

namespace pfslam {
namespace detail {

vtkSmartPointer<vtkRenderWindow> makeOffscreenWindow(const std::vector<vtkRenderer*>& renderers,
                                                     int width, int height) {
  if (width <= 0 || height <= 0)
    throw Error("offscreen render size must be positive, got " + std::to_string(width) + "x" +
                std::to_string(height));
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(8);
  window->SetSize(width, height);
  for (vtkRenderer* r : renderers) window->AddRenderer(r);
  return window;
}

void detachRenderers(vtkRenderWindow* window, const std::vector<vtkRenderer*>& renderers) {
  for (vtkRenderer* r : renderers) window->RemoveRenderer(r);
  window->Finalize();
}

}  // namespace detail

cv::Mat renderToImage(const std::vector<vtkRenderer*>& renderers, int width, int height) {
  vtkSmartPointer<vtkRenderWindow> window = detail::makeOffscreenWindow(renderers, width, height);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  vtkImageData* image = grab->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  auto* pixels = static_cast<unsigned char*>(image->GetScalarPointer());
  cv::Mat rgb(dims[1], dims[0], CV_8UC3);
  // VTK's row 0 is the bottom of the frame; images put row 0 at the top.
  for (int row = 0; row < dims[1]; ++row)
    std::memcpy(rgb.ptr(row), pixels + static_cast<std::size_t>(dims[1] - 1 - row) * dims[0] * 3,
                static_cast<std::size_t>(dims[0]) * 3);
  detail::detachRenderers(window, renderers);
  if (rgb.cols != width || rgb.rows != height)
    throw Error("offscreen render returned " + std::to_string(rgb.cols) + "x" +
                std::to_string(rgb.rows) + " instead of " + std::to_string(width) + "x" +
                std::to_string(height));
  return rgb;
}

cv::Mat renderToImage(MapScene& scene, int width, int height) {
  return renderToImage(std::vector<vtkRenderer*>{scene.renderer()}, width, height);
}

cv::Mat renderToImage(ChartFigure& chart, int width, int height) {
  return renderToImage(std::vector<vtkRenderer*>{chart.renderer()}, width, height);
}

}  // namespace pfslam
