#include "bridge/vtk_view_widget.h"

#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QPainter>
#include <QResizeEvent>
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
// current and whether it is current; the host here is the widget's own context.
void onMakeCurrent(vtkObject*, unsigned long, void* widget, void*) {
  static_cast<VtkViewWidget*>(widget)->makeContextCurrent();
}

void onIsCurrent(vtkObject*, unsigned long, void* widget, void* answer) {
  *static_cast<bool*>(answer) = static_cast<VtkViewWidget*>(widget)->isContextCurrent();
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
    : QWidget(parent), window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  // paintEvent() covers every pixel with the frame: no background erase first.
  setAttribute(Qt::WA_OpaquePaintEvent);
  setAttribute(Qt::WA_NoSystemBackground);
  window_->SetReadyForRendering(false);
  window_->SetOwnContext(false);
  // VTK renders into its own render framebuffer and readFrame() reads it there:
  // SwapBuffers off skips the copy into VTK's display framebuffer (a full-frame blit,
  // ≈ 5 ms per frame under llvmpipe).
  window_->SetFrameBlitModeToNoBlit();
  window_->SwapBuffersOff();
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
  if (context_) context_->makeCurrent(surface_.get());
  for (const auto& r : renderers_) window_->RemoveRenderer(r);
  if (context_) {
    window_->Finalize();
    context_->doneCurrent();
  }
}

void VtkViewWidget::makeContextCurrent() {
  // Always binds, even when Qt believes this context is current: Qt only remembers the
  // last context it made current, and a figure export's offscreen VTK window binds (and
  // on Finalize() unbinds) its own GLX context behind Qt's back. Trusting that memory
  // made VTK create this view's buffers with no context or in the export's context
  // ("attribute without a handleless buffer", then a crash in the driver; issue 15).
  // Binding a context that is already current is a no-op in Mesa's GLX.
  if (context_) context_->makeCurrent(surface_.get());
}

bool VtkViewWidget::isContextCurrent() const {
  return context_ && QOpenGLContext::currentContext() == context_.get();
}

bool VtkViewWidget::ensureContext() {
  if (context_) return true;
  if (contextFailed_) return false;
  auto surface = std::make_unique<QOffscreenSurface>();
  surface->setFormat(QSurfaceFormat::defaultFormat());
  surface->create();
  auto context = std::make_unique<QOpenGLContext>();
  context->setFormat(QSurfaceFormat::defaultFormat());
  const QSurfaceFormat got = context->format();
  if (!surface->isValid() || !context->create() || !context->makeCurrent(surface.get()) ||
      context->format().version() < qMakePair(3, 2)) {
    contextFailed_ = true;
    qWarning("VtkViewWidget: no OpenGL 3.2 context (asked for %d.%d)", got.majorVersion(),
             got.minorVersion());
    return false;
  }
  surface_ = std::move(surface);
  context_ = std::move(context);
  // A new context: VTK loads its GL functions and creates its objects in it.
  window_->SetReadyForRendering(true);
  window_->SetForceMaximumHardwareLineWidth(1);
  window_->OpenGLInitContext();
  return true;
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
  makeContextCurrent();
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
  renderFrame();
  return frame_;
}

void VtkViewWidget::fitView() {
  fitted_ = true;
  updateWindowSize();
  for (const auto& r : renderers_) fit_(r);
  update();
  emit cameraChanged();
}

bool VtkViewWidget::worldAt(const QPointF& position, double& x, double& y) const {
  const qreal dpr = devicePixelRatioF();
  double vx = 0, vy = 0;
  int vw = 0, vh = 0;
  vtkRenderer* r = rendererAt(position.x() * dpr, (height() - position.y()) * dpr, vx, vy, vw, vh);
  if (!r || vh <= 0) return false;
  vtkCamera* camera = r->GetActiveCamera();
  double f[3];
  camera->GetFocalPoint(f);
  const double metresPerPixel = 2.0 * camera->GetParallelScale() / vh;
  x = f[0] + (vx - 0.5 * vw) * metresPerPixel;
  y = f[1] + (vy - 0.5 * vh) * metresPerPixel;
  return true;
}

QPointF VtkViewWidget::widgetAt(const QPointF& near, double x, double y) const {
  const qreal dpr = devicePixelRatioF();
  double vx = 0, vy = 0;
  int vw = 0, vh = 0;
  vtkRenderer* r = rendererAt(near.x() * dpr, (height() - near.y()) * dpr, vx, vy, vw, vh);
  if (!r || vh <= 0) return near;
  vtkCamera* camera = r->GetActiveCamera();
  double f[3];
  camera->GetFocalPoint(f);
  const double pixelsPerMetre = vh / (2.0 * camera->GetParallelScale());
  // Device pixels from the viewport's lower-left corner, then the widget's frame.
  const double px = 0.5 * vw + (x - f[0]) * pixelsPerMetre + (near.x() * dpr - vx);
  const double py = 0.5 * vh + (y - f[1]) * pixelsPerMetre + ((height() - near.y()) * dpr - vy);
  return QPointF(px / dpr, height() - py / dpr);
}

void VtkViewWidget::updateWindowSize() {
  const qreal dpr = devicePixelRatioF();
  const int w = std::max(1, static_cast<int>(std::lround(width() * dpr)));
  const int h = std::max(1, static_cast<int>(std::lround(height() * dpr)));
  const int* size = window_->GetSize();
  if (size[0] != w || size[1] != h) window_->SetSize(w, h);
}

void VtkViewWidget::renderFrame() {
  if (!ensureContext()) return;
  makeContextCurrent();
  updateWindowSize();
  // Other code may have used the context (VTK's cache must match): re-read the state.
  vtkOpenGLState* state = window_->GetState();
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);
  window_->Render();
  state->Pop();
  readFrame();
}

void VtkViewWidget::readFrame() {
  QOpenGLExtraFunctions* gl = context_->extraFunctions();
  vtkOpenGLFramebufferObject* framebuffer = window_->GetRenderFramebuffer();
  const int* size = framebuffer->GetLastSize();
  vtkOpenGLState* state = window_->GetState();
  state->PushFramebufferBindings();
  framebuffer->Bind();
  framebuffer->ActivateDrawBuffer(0);
  framebuffer->ActivateReadBuffer(0);
  // Opaque alpha (renderers clear with alpha 0): the image is painted as RGB32.
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  state->vtkglClearColor(0.0, 0.0, 0.0, 1.0);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (frame_.width() != size[0] || frame_.height() != size[1])
    frame_ = QImage(size[0], size[1], QImage::Format_RGB32);
  // BGRA bytes are Format_RGB32 on little-endian machines (0xAARRGGBB words).
  gl->glPixelStorei(GL_PACK_ALIGNMENT, 4);
  gl->glReadPixels(0, 0, size[0], size[1], GL_BGRA, GL_UNSIGNED_BYTE, frame_.bits());
  state->PopFramebufferBindings();
  frame_.mirror(false, true);  // GL's first row is the bottom one
  frame_.setDevicePixelRatio(devicePixelRatioF());
}

void VtkViewWidget::paintEvent(QPaintEvent*) {
  renderFrame();
  QPainter painter(this);
  if (frame_.isNull()) {
    painter.fillRect(rect(), palette().window());
    painter.drawText(rect(), Qt::AlignCenter, tr("No OpenGL 3.2 context: the view cannot draw"));
    return;
  }
  painter.drawImage(QPointF(0, 0), frame_);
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
    return QWidget::mousePressEvent(event);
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
  if (!dragging_ || !dragRenderer_) return QWidget::mouseMoveEvent(event);
  const qreal dpr = devicePixelRatioF();
  const QPointF delta = (event->position() - lastPos_) * dpr;
  lastPos_ = event->position();
  const int* size = dragRenderer_->GetSize();
  panCamera2d(dragRenderer_, delta.x(), -delta.y(), size[1]);  // Qt's y grows downwards
  fitted_ = false;
  update();
  emit cameraChanged();
  event->accept();
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* event) {
  if (!dragging_) return QWidget::mouseReleaseEvent(event);
  dragging_ = false;
  dragRenderer_ = nullptr;
  event->accept();
}

void VtkViewWidget::mouseDoubleClickEvent(QMouseEvent* event) {
  if (!navigation2d_ || event->button() != Qt::LeftButton)
    return QWidget::mouseDoubleClickEvent(event);
  fitView();
  event->accept();
}

void VtkViewWidget::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (navigation2d_ && fitted_ && !renderers_.empty()) fitView();
}

void VtkViewWidget::wheelEvent(QWheelEvent* event) {
  if (!navigation2d_) return QWidget::wheelEvent(event);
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
  fitted_ = false;
  update();
  emit cameraChanged();
  event->accept();
}

}  // namespace pfslam
