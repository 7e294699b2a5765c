#pragma once
// Form fields made from the option schema (core/common/option_schema.h): range, unit
// suffix and tooltip (help, bounds, engines, key) come from the option's row, so the
// form never declares them again. Angles (unit "rad") are shown in degrees.
#include <functional>

#include <QString>
#include <QStringList>
#include <QWidget>

#include "common/option_schema.h"

namespace pfslam {

// How a field looks beyond what the schema says: spin-box step and decimals (in the
// shown unit), and labels for the items of a choice or boolean (default: the choice
// names; Off/On).
struct OptionLook {
  double step = 0.1;
  int decimals = 3;
  QStringList labels;
};

// A QSpinBox (integer, count), QDoubleSpinBox (number) or QComboBox (choice, boolean).
QWidget* makeOptionField(const OptionInfo& info, const OptionLook& look, QWidget* parent);
// Shows `value` (the option's JSON value) without emitting a change.
void showOptionValue(QWidget* field, const OptionInfo& info, const nlohmann::json& value);
// The field's value as the option's JSON value (degrees back to radians).
nlohmann::json optionFieldValue(const QWidget* field, const OptionInfo& info);
// Calls `edited` once per committed edit of the field.
void onOptionEdited(QWidget* field, QObject* context, std::function<void()> edited);
// Help, bounds (in the shown unit), engines and key, one per line.
QString optionTooltip(const OptionInfo& info);

}  // namespace pfslam
