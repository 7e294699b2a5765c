#pragma once
// The offscreen render window shared by renderToImage() and the vector exporters.
#include <vector>

#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

class vtkRenderer;

namespace pfslam::detail {

// An offscreen window of width × height pixels holding `renderers` (8× multisampling).
vtkSmartPointer<vtkRenderWindow> makeOffscreenWindow(const std::vector<vtkRenderer*>& renderers,
                                                     int width, int height);
// Removes the renderers (releasing their graphics resources) and closes the window.
void detachRenderers(vtkRenderWindow* window, const std::vector<vtkRenderer*>& renderers);

}  // namespace pfslam::detail
