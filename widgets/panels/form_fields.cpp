#include "panels/form_fields.h"

#include <QCoreApplication>
#include <QEvent>
#include <QSignalBlocker>

namespace pfslam {

namespace {
// Passes wheel events of an unfocused field on to its parent, so that scrolling the
// form over a field scrolls the form instead of changing the value (and restarting the
// run); a focused field (clicked or tabbed into) still takes the wheel.
class WheelGuard : public QObject {
 public:
  using QObject::QObject;
  bool eventFilter(QObject* watched, QEvent* event) override {
    auto* widget = qobject_cast<QWidget*>(watched);
    if (event->type() != QEvent::Wheel || !widget || widget->hasFocus()) return false;
    if (QWidget* parent = widget->parentWidget()) QCoreApplication::sendEvent(parent, event);
    return true;
  }
};
}  // namespace

void guardWheel(QWidget* field) {
  field->setFocusPolicy(Qt::StrongFocus);
  field->installEventFilter(new WheelGuard(field));
}

QDoubleSpinBox* makeDoubleField(const DoubleFieldSpec& spec, double value, QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setDecimals(spec.decimals);
  box->setRange(spec.min, spec.max);
  box->setSingleStep(spec.step);
  box->setSuffix(spec.suffix);
  box->setToolTip(spec.tooltip);
  box->setKeyboardTracking(false);  // one valueChanged per edit, not per keystroke
  box->setValue(value);
  guardWheel(box);
  return box;
}

QSpinBox* makeIntField(const IntFieldSpec& spec, int value, QWidget* parent) {
  auto* box = new QSpinBox(parent);
  box->setRange(spec.min, spec.max);
  box->setSingleStep(spec.step);
  box->setSuffix(spec.suffix);
  box->setToolTip(spec.tooltip);
  box->setKeyboardTracking(false);
  box->setValue(value);
  guardWheel(box);
  return box;
}

void setSilently(QDoubleSpinBox* box, double value) {
  const QSignalBlocker block(box);
  box->setValue(value);
}

void setSilently(QSpinBox* box, int value) {
  const QSignalBlocker block(box);
  box->setValue(value);
}

void setSilently(QComboBox* box, int index) {
  const QSignalBlocker block(box);
  box->setCurrentIndex(index);
}

}  // namespace pfslam
