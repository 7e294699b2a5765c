#pragma once
// Small factories for the panels' form fields: every numeric field shows its unit as a
// suffix, is limited to its valid range and explains itself in a tooltip.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QString>

namespace pfslam {

struct DoubleFieldSpec {
  double min = 0.0;
  double max = 1.0;
  double step = 0.1;
  int decimals = 2;
  QString suffix;  // unit, with its leading space (" m", " rad")
  QString tooltip;
};

struct IntFieldSpec {
  int min = 0;
  int max = 100;
  int step = 1;
  QString suffix;
  QString tooltip;
};

// Wheel events over the field scroll its parent unless the field has the keyboard focus
// (the factories below apply it; combo boxes built elsewhere call it).
void guardWheel(QWidget* field);

QDoubleSpinBox* makeDoubleField(const DoubleFieldSpec& spec, double value, QWidget* parent);
QSpinBox* makeIntField(const IntFieldSpec& spec, int value, QWidget* parent);

// Sets a spin box without emitting valueChanged (for loading presets into the form).
void setSilently(QDoubleSpinBox* box, double value);
void setSilently(QSpinBox* box, int value);
void setSilently(QComboBox* box, int index);

}  // namespace pfslam
