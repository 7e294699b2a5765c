#pragma once
// VtkViewWidget: the Qt ↔ VTK bridge (DESIGN.md, Views). Debian's VTK 9.1 has no Qt 6
// module, so this QOpenGLWidget owns a vtkGenericOpenGLRenderWindow that draws into
// the widget's context: own-context off, OpenGLInitContext() in initializeGL(),
// Render() in paintGL(), then VTK's display framebuffer blitted into the widget's
// framebuffer (defaultFramebufferObject()).
//
// Shows any set of vtkRenderers (a MapScene, a ChartFigure, several side by side).
// With 2D navigation on (the default), left/middle drag pans, the wheel zooms about
// the cursor and a double click (or fitView()) fits the view; navigation acts on the
// renderer under the cursor. Call update() (QWidget) to repaint after changing a scene.
#include <QOpenGLWidget>
#include <functional>
#include <vector>

#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace pfslam {

class VtkViewWidget : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkViewWidget(QWidget* parent = nullptr);
  ~VtkViewWidget() override;

  // Sets the default surface format VTK needs (OpenGL 3.2 core, depth + stencil,
  // no multisampling at the Qt level). Call before constructing QApplication.
  static void setDefaultSurfaceFormat();

  // Renderers shown, drawn in order (each keeps its own viewport). The widget does not
  // own them; they must outlive the widget or be removed first.
  void addRenderer(vtkRenderer* renderer);
  void removeRenderer(vtkRenderer* renderer);
  // Shortcut for one renderer (removes the others).
  void setRenderer(vtkRenderer* renderer);

  // Called by fitView() for each renderer; default: fit the camera to the visible
  // props. MapScene users set it to call MapScene::fitCamera().
  void setFitFunction(std::function<void(vtkRenderer*)> fit);

  // Mouse navigation (pan, zoom, fit) on the renderers' cameras. Charts turn it off.
  void setNavigation2d(bool enabled) { navigation2d_ = enabled; }

  vtkGenericOpenGLRenderWindow* renderWindow() const;

  // Renders now and returns the widget's frame (device pixels). For tests and snapshots.
  QImage grabImage();

 public slots:
  void fitView();

 signals:
  // Emitted after the camera changed through the mouse or fitView().
  void cameraChanged();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void resizeGL(int w, int h) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  // Renderer under a point in device pixels (y up), with the viewport's pixel size and
  // the point relative to the viewport's lower-left corner.
  vtkRenderer* rendererAt(double x, double y, double& vx, double& vy, int& vw, int& vh) const;
  void updateWindowSize();
  // Copies VTK's display framebuffer into the widget's framebuffer.
  void blitToWidget();

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  std::vector<vtkSmartPointer<vtkRenderer>> renderers_;
  std::function<void(vtkRenderer*)> fit_;
  bool navigation2d_ = true;
  bool dragging_ = false;
  vtkRenderer* dragRenderer_ = nullptr;
  QPointF lastPos_;
};

}  // namespace pfslam
