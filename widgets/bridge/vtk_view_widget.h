#pragma once
// VtkViewWidget: the Qt ↔ VTK bridge (DESIGN.md, Views). Debian's VTK 9.1 has no Qt 6
// module, so this widget owns a vtkGenericOpenGLRenderWindow that draws with the
// widget's own QOpenGLContext on a QOffscreenSurface (own-context off,
// OpenGLInitContext() once the context exists, 3.2 core). paintEvent() renders, reads
// VTK's render framebuffer back into a QImage and paints it with QPainter.
//
// Why not a QOpenGLWidget: a top-level window holding one composes the whole window
// with OpenGL on every frame (Qt's backing store turns to GL composition). Under a
// software renderer (Mesa llvmpipe, Xvfb) that composition and present of 1920×1080
// cost as much as VTK's own render; the map view ran at 10 frames/s while the demo
// ran. Reading back only the view's pixels keeps the window on Qt's raster backing
// store, which flushes just the view's rectangle.
//
// Shows any set of vtkRenderers (a MapScene, a ChartFigure, several side by side).
// With 2D navigation on (the default), left/middle drag pans, the wheel zooms about
// the cursor and a double click (or fitView()) fits the view; navigation acts on the
// renderer under the cursor. Call update() (QWidget) to repaint after changing a scene.
#include <QImage>
#include <QPointF>
#include <QWidget>
#include <functional>
#include <memory>
#include <vector>

#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;
class QOffscreenSurface;
class QOpenGLContext;

namespace pfslam {

class VtkViewWidget : public QWidget {
  Q_OBJECT

 public:
  explicit VtkViewWidget(QWidget* parent = nullptr);
  ~VtkViewWidget() override;

  // Sets the default surface format VTK needs (OpenGL 3.2 core, depth + stencil,
  // no multisampling at the Qt level); the view's context uses it. Call before
  // constructing QApplication.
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
  // With navigation on: true after fitView() until the user pans or zooms. While true, a
  // resize fits again, so the data fills the new size (a maximised window) instead of
  // keeping the old view's scale in a larger widget.
  bool isFitted() const { return fitted_; }

  vtkGenericOpenGLRenderWindow* renderWindow() const;

  // The world point (x, y in metres, the renderer's parallel 2D camera) under a point
  // of the widget (logical pixels, y down); false when no renderer is there.
  bool worldAt(const QPointF& position, double& x, double& y) const;
  // The widget point (logical pixels) where world point (x, y) of the renderer under
  // `near` is drawn (the same renderer, for side-by-side views).
  QPointF widgetAt(const QPointF& near, double x, double y) const;

  // Renders now and returns the widget's frame (device pixels). For tests and snapshots.
  // Works on a hidden widget too (the context draws on an offscreen surface).
  QImage grabImage();

  // Whether an OpenGL 3.2 context could be made; false leaves the view painting a
  // message instead of the scene.
  bool hasContext() const { return context_ != nullptr; }

  // For VTK's make-current / is-current requests (vtkGenericOpenGLRenderWindow events).
  void makeContextCurrent();
  bool isContextCurrent() const;

 public slots:
  void fitView();

 signals:
  // Emitted after the camera changed through the mouse or fitView().
  void cameraChanged();

 protected:
  // Renders the renderers into frame_ (VTK Render + read-back). Subclasses may wrap it
  // (MapView counts and times the frames).
  virtual void renderFrame();
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  // Renderer under a point in device pixels (y up), with the viewport's pixel size and
  // the point relative to the viewport's lower-left corner.
  vtkRenderer* rendererAt(double x, double y, double& vx, double& vy, int& vw, int& vh) const;
  void updateWindowSize();
  // Creates the context and surface and lets VTK load its functions, once.
  bool ensureContext();
  // Copies VTK's render framebuffer into frame_ (top row first, opaque).
  void readFrame();

  // Declared surface first: the context is destroyed before the surface it was made on.
  std::unique_ptr<QOffscreenSurface> surface_;
  std::unique_ptr<QOpenGLContext> context_;
  bool contextFailed_ = false;
  QImage frame_;

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  std::vector<vtkSmartPointer<vtkRenderer>> renderers_;
  std::function<void(vtkRenderer*)> fit_;
  bool navigation2d_ = true;
  bool fitted_ = true;  // the cameras are as the last fit left them (isFitted())
  bool dragging_ = false;
  vtkRenderer* dragRenderer_ = nullptr;
  QPointF lastPos_;
};

}  // namespace pfslam
