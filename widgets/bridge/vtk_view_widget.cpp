#include "bridge/vtk_view_widget.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <cmath>

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include "scene/camera_2d.h"
#include "scene/map_scene.h"

namespace pfslam {
namespace {

// vtkGenericOpenGLRenderWindow asks its host, through events, to make the context
// current and whether it is current; the host here is the QOpenGLWidget.
// Context-level makeCurrent, as VTK's own Qt adapter does: QOpenGLWidget::makeCurrent()
// would also bind the widget's framebuffer behind VTK's state cache, so that VTK's
// framebuffer set-up (which calls MakeCurrent() midway) attached its textures to Qt's
// framebuffer and left its own ones incomplete.
void onMakeCurrent(vtkObject*, unsigned long, void* widget, void*) {
  auto* self = static_cast<VtkViewWidget*>(widget);
  QOpenGLContext* context = self->context();
  if (context == nullptr || QOpenGLContext::currentContext() == context) return;
  context->makeCurrent(context->surface());
}

void onIsCurrent(vtkObject*, unsigned long, void* widget, void* answer) {
  auto* self = static_cast<VtkViewWidget*>(widget);
  *static_cast<bool*>(answer) =
      self->context() != nullptr && QOpenGLContext::currentContext() == self->context();
}

void onSupportsOpenGL(vtkObject*, unsigned long, void*, void* answer) {
  *static_cast<int*>(answer) = 1;
}

void onIsDirect(vtkObject*, unsigned long, void*, void* answer) {
  *static_cast<int*>(answer) = 1;
}

void defaultFit(vtkRenderer* renderer) {
  double b[6];
  renderer->ComputeVisiblePropBounds(b);
  const Bounds2 bounds{b[0], b[1], b[2], b[3]};
  const int* size = renderer->GetSize();
  fitCamera2d(renderer, bounds, size[0], size[1]);
}

}  // namespace

VtkViewWidget::VtkViewWidget(QWidget* parent)
    : QOpenGLWidget(parent), window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  window_->SetReadyForRendering(false);
  window_->SetOwnContext(false);
  // VTK renders into its own framebuffers; paintGL() blits its display framebuffer
  // into the widget's (SwapBuffers on makes Frame() fill the display framebuffer).
  window_->SetFrameBlitModeToNoBlit();
  window_->SwapBuffersOn();
  window_->SetMultiSamples(0);  // Mesa cannot blit a multisampled VTK framebuffer here
  const std::pair<unsigned long, void (*)(vtkObject*, unsigned long, void*, void*)> hooks[] = {
      {vtkCommand::WindowMakeCurrentEvent, onMakeCurrent},
      {vtkCommand::WindowIsCurrentEvent, onIsCurrent},
      {vtkCommand::WindowSupportsOpenGLEvent, onSupportsOpenGL},
      {vtkCommand::WindowIsDirectEvent, onIsDirect}};
  for (const auto& [event, function] : hooks) {
    vtkNew<vtkCallbackCommand> command;
    command->SetClientData(this);
    command->SetCallback(function);
    window_->AddObserver(event, command);
  }
  fit_ = defaultFit;
}

VtkViewWidget::~VtkViewWidget() {
  // Release VTK's GL objects while the widget's context still exists.
  makeCurrent();
  for (const auto& r : renderers_) window_->RemoveRenderer(r);
  window_->Finalize();
  doneCurrent();
}

void VtkViewWidget::setDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  format.setSamples(0);  // VTK multisamples in its own framebuffer
  QSurfaceFormat::setDefaultFormat(format);
}

void VtkViewWidget::addRenderer(vtkRenderer* renderer) {
  if (!renderer || window_->HasRenderer(renderer)) return;
  renderers_.emplace_back(renderer);
  window_->AddRenderer(renderer);
  update();
}

void VtkViewWidget::removeRenderer(vtkRenderer* renderer) {
  if (!window_->HasRenderer(renderer)) return;
  if (context()) makeCurrent();
  window_->RemoveRenderer(renderer);
  std::erase_if(renderers_, [renderer](const auto& r) { return r.Get() == renderer; });
  update();
}

void VtkViewWidget::setRenderer(vtkRenderer* renderer) {
  while (!renderers_.empty()) removeRenderer(renderers_.back());
  addRenderer(renderer);
}

void VtkViewWidget::setFitFunction(std::function<void(vtkRenderer*)> fit) {
  fit_ = fit ? std::move(fit) : defaultFit;
}

vtkGenericOpenGLRenderWindow* VtkViewWidget::renderWindow() const {
  return window_;
}

QImage VtkViewWidget::grabImage() {
  return grabFramebuffer();
}

void VtkViewWidget::fitView() {
  updateWindowSize();
  for (const auto& r : renderers_) fit_(r);
  update();
  emit cameraChanged();
}

void VtkViewWidget::initializeGL() {
  // A (new) context: VTK loads its GL functions and creates its objects in it.
  window_->SetReadyForRendering(true);
  window_->SetForceMaximumHardwareLineWidth(1);
  window_->SetOwnContext(false);
  window_->OpenGLInitContext();
}

void VtkViewWidget::updateWindowSize() {
  const qreal dpr = devicePixelRatioF();
  const int w = std::max(1, static_cast<int>(std::lround(width() * dpr)));
  const int h = std::max(1, static_cast<int>(std::lround(height() * dpr)));
  const int* size = window_->GetSize();
  if (size[0] != w || size[1] != h) window_->SetSize(w, h);
}

void VtkViewWidget::resizeGL(int, int) {
  updateWindowSize();
}

void VtkViewWidget::paintGL() {
  updateWindowSize();
  // Qt changed GL state behind VTK's cache (it bound this widget's framebuffer, among
  // others): re-read it before VTK renders.
  vtkOpenGLState* state = window_->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);  // Qt leaves GL_LESS; VTK expects GL_LEQUAL
  window_->Render();
  state->Pop();
  blitToWidget();
}

void VtkViewWidget::blitToWidget() {
  QOpenGLExtraFunctions* gl = context()->extraFunctions();
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  const GLenum colour0 = GL_COLOR_ATTACHMENT0;
  gl->glDrawBuffers(1, &colour0);
  gl->glDisable(GL_SCISSOR_TEST);
  window_->GetState()->vtkglDisable(GL_SCISSOR_TEST);
  const int* size = window_->GetRenderFramebuffer()->GetLastSize();
  window_->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, size[0], size[1],
                                  GL_COLOR_BUFFER_BIT, GL_NEAREST);
  // Opaque alpha: Qt composes the widget's framebuffer with what lies below it.
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

vtkRenderer* VtkViewWidget::rendererAt(double x, double y, double& vx, double& vy, int& vw,
                                       int& vh) const {
  const int* size = window_->GetSize();
  for (auto it = renderers_.rbegin(); it != renderers_.rend(); ++it) {
    double vp[4];
    (*it)->GetViewport(vp);
    const double x0 = vp[0] * size[0], y0 = vp[1] * size[1];
    const double x1 = vp[2] * size[0], y1 = vp[3] * size[1];
    if (x < x0 || x >= x1 || y < y0 || y >= y1) continue;
    vx = x - x0;
    vy = y - y0;
    vw = static_cast<int>(std::lround(x1 - x0));
    vh = static_cast<int>(std::lround(y1 - y0));
    return *it;
  }
  return nullptr;
}

void VtkViewWidget::mousePressEvent(QMouseEvent* event) {
  if (!navigation2d_ || !(event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton))
    return QOpenGLWidget::mousePressEvent(event);
  updateWindowSize();
  const qreal dpr = devicePixelRatioF();
  double vx = 0, vy = 0;
  int vw = 0, vh = 0;
  dragRenderer_ = rendererAt(event->position().x() * dpr, (height() - event->position().y()) * dpr,
                             vx, vy, vw, vh);
  dragging_ = dragRenderer_ != nullptr;
  lastPos_ = event->position();
  event->accept();
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* event) {
  if (!dragging_ || !dragRenderer_) return QOpenGLWidget::mouseMoveEvent(event);
  const qreal dpr = devicePixelRatioF();
  const QPointF delta = (event->position() - lastPos_) * dpr;
  lastPos_ = event->position();
  const int* size = dragRenderer_->GetSize();
  panCamera2d(dragRenderer_, delta.x(), -delta.y(), size[1]);  // Qt's y grows downwards
  update();
  emit cameraChanged();
  event->accept();
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* event) {
  if (!dragging_) return QOpenGLWidget::mouseReleaseEvent(event);
  dragging_ = false;
  dragRenderer_ = nullptr;
  event->accept();
}

void VtkViewWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  if (!navigation2d_ || event->button() != Qt::LeftButton)
    return QOpenGLWidget::mouseDoubleClickEvent(event);
  fitView();
  event->accept();
}

void VtkViewWidget::wheelEvent(QWheelEvent* event) {
  if (!navigation2d_) return QOpenGLWidget::wheelEvent(event);
  updateWindowSize();
  const qreal dpr = devicePixelRatioF();
  double vx = 0, vy = 0;
  int vw = 0, vh = 0;
  vtkRenderer* renderer = rendererAt(event->position().x() * dpr,
                                     (height() - event->position().y()) * dpr, vx, vy, vw, vh);
  if (!renderer) return;
  // One wheel notch (120 units) zooms by 1.2×.
  const double factor = std::pow(1.2, event->angleDelta().y() / 120.0);
  zoomCamera2d(renderer, factor, vx, vy, vw, vh);
  update();
  emit cameraChanged();
  event->accept();
}

}  // namespace pfslam
