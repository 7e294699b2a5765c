#pragma once
// MapTools: the map view's pointer tools, over the VTK bridge widget (an event filter;
// nothing in the scenes changes):
//  - cursor readout: the world x, y (metres, map frame) under the pointer (cursorMoved);
//  - measure: while on, a left drag draws a ruler from the press to the pointer and
//    reports its length (m) and direction (degrees from the map's +x axis,
//    counter-clockwise); pan and zoom work again when it is off. The ruler is painted
//    by a transparent overlay widget and stays, in world coordinates, until the next
//    measurement or until the tool is turned off.
#include <QObject>
#include <QPointF>
#include <optional>

namespace pfslam {

class VtkViewWidget;

struct Measurement {
  QPointF from, to;  // world, metres
  double length() const;
  double angleDegrees() const;  // atan2(dy, dx), (-180, 180]
};

class MapTools : public QObject {
  Q_OBJECT
 public:
  explicit MapTools(VtkViewWidget* view);

  void setMeasuring(bool on);
  bool measuring() const { return measuring_; }
  const std::optional<Measurement>& measurement() const { return measurement_; }

 signals:
  // World point under the pointer; `inside` false when the pointer left the map.
  void cursorMoved(double x, double y, bool inside);
  void measured(const pfslam::Measurement& measurement);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  class Overlay;
  bool onMouse(QEvent* event);

  VtkViewWidget* view_;
  Overlay* overlay_;
  bool measuring_ = false;
  bool dragging_ = false;
  QPointF anchor_;  // widget point of the press (picks the renderer side by side)
  std::optional<Measurement> measurement_;
};

}  // namespace pfslam
