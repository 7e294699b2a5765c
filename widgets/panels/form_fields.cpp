#include "panels/form_fields.h"

#include <QSignalBlocker>

namespace pfslam {

QDoubleSpinBox* makeDoubleField(const DoubleFieldSpec& spec, double value, QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setDecimals(spec.decimals);
  box->setRange(spec.min, spec.max);
  box->setSingleStep(spec.step);
  box->setSuffix(spec.suffix);
  box->setToolTip(spec.tooltip);
  box->setKeyboardTracking(false);  // one valueChanged per edit, not per keystroke
  box->setValue(value);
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
