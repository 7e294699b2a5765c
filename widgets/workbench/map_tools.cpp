#include "workbench/map_tools.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWidget>
#include <cmath>

#include "bridge/vtk_view_widget.h"
#include "geometry/angle.h"

namespace pfslam {

double Measurement::length() const {
  return std::hypot(to.x() - from.x(), to.y() - from.y());
}

double Measurement::angleDegrees() const {
  return radToDeg(std::atan2(to.y() - from.y(), to.x() - from.x()));
}

// Paints the ruler over the view; lets every mouse event through to the view.
class MapTools::Overlay : public QWidget {
 public:
  Overlay(MapTools* tools, VtkViewWidget* view) : QWidget(view), tools_(tools), view_(view) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    setObjectName("measureOverlay");
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    const auto& m = tools_->measurement();
    if (!m || !tools_->measuring()) return;
    const QPointF a = view_->widgetAt(tools_->anchor_, m->from.x(), m->from.y());
    const QPointF b = view_->widgetAt(tools_->anchor_, m->to.x(), m->to.y());
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.setPen(QPen(QColor(20, 20, 20), 2.0));
    p.drawLine(a, b);
    p.setBrush(Qt::white);
    for (const QPointF& end : {a, b}) p.drawEllipse(end, 3.5, 3.5);
    const QString text =
        QString("%1 m, %2\u00b0").arg(m->length(), 0, 'f', 2).arg(m->angleDegrees(), 0, 'f', 1);
    const QRectF box = p.fontMetrics().boundingRect(text).adjusted(-4, -2, 4, 2);
    const QRectF at = box.translated(b + QPointF(10, -10) - box.bottomLeft());
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 220));
    p.drawRect(at);
    p.setPen(QColor(20, 20, 20));
    p.drawText(at, Qt::AlignCenter, text);
  }

 private:
  MapTools* tools_;
  VtkViewWidget* view_;
};

MapTools::MapTools(VtkViewWidget* view)
    : QObject(view), view_(view), overlay_(new Overlay(this, view)) {
  view_->setMouseTracking(true);  // the readout follows the pointer without a button
  view_->installEventFilter(this);
  overlay_->resize(view_->size());
}

void MapTools::setMeasuring(bool on) {
  measuring_ = on;
  dragging_ = false;
  if (!on) measurement_.reset();
  view_->setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
  overlay_->update();
}

bool MapTools::eventFilter(QObject* watched, QEvent* event) {
  if (watched != view_) return false;
  switch (event->type()) {
    case QEvent::Resize:
      overlay_->resize(view_->size());
      return false;
    case QEvent::Leave:
      emit cursorMoved(0.0, 0.0, false);
      return false;
    case QEvent::Paint:
      overlay_->update();  // the camera may have moved: the ruler follows the world
      return false;
    case QEvent::MouseButtonPress:
    case QEvent::MouseMove:
    case QEvent::MouseButtonRelease:
      return onMouse(event);
    default:
      return false;
  }
}

bool MapTools::onMouse(QEvent* event) {
  const auto* mouse = static_cast<QMouseEvent*>(event);
  const QPointF at = mouse->position();
  double x = 0.0, y = 0.0;
  const bool inside = view_->worldAt(dragging_ ? anchor_ : at, x, y);
  if (dragging_) view_->worldAt(at, x, y);  // metres along the press's renderer
  if (event->type() == QEvent::MouseMove) emit cursorMoved(x, y, inside);
  if (!measuring_) return false;  // pan and zoom as usual
  if (event->type() == QEvent::MouseButtonPress && mouse->button() == Qt::LeftButton && inside) {
    dragging_ = true;
    anchor_ = at;
    measurement_ = Measurement{{x, y}, {x, y}};
  } else if (dragging_ && measurement_) {
    measurement_->to = QPointF(x, y);
    if (event->type() == QEvent::MouseButtonRelease) {
      dragging_ = false;
      emit measured(*measurement_);
    }
  }
  overlay_->update();
  return event->type() != QEvent::MouseMove || dragging_;
}

}  // namespace pfslam
