#include "panels/option_fields.h"

#include <algorithm>
#include <climits>
#include <numbers>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSpinBox>

#include "panels/form_fields.h"

namespace pfslam {
namespace {

constexpr double kGuiLimit = 1e9;  // spin-box end where the schema has none

bool isAngle(const OptionInfo& info) {
  return info.unit == "rad";
}
double scaleOf(const OptionInfo& info) {
  return isAngle(info) ? 180.0 / std::numbers::pi : 1.0;
}

QString suffixOf(const OptionInfo& info) {
  if (isAngle(info)) return QString::fromUtf8(" °");
  return info.unit.empty() ? QString() : " " + QString::fromStdString(info.unit);
}

double lowEnd(const OptionInfo& info) {
  return std::isfinite(info.bounds.min) ? info.bounds.min * scaleOf(info) : -kGuiLimit;
}
double highEnd(const OptionInfo& info) {
  return std::isfinite(info.bounds.max) ? info.bounds.max * scaleOf(info) : kGuiLimit;
}
int intEnd(double v) {
  return static_cast<int>(std::clamp(v, double(INT_MIN), double(INT_MAX)));
}

}  // namespace

QString optionTooltip(const OptionInfo& info) {
  QString tip = QString::fromStdString(info.help);
  OptionInfo shown = info;
  shown.bounds.min = lowEnd(info), shown.bounds.max = highEnd(info);
  if (!std::isfinite(info.bounds.min)) shown.bounds.min = -INFINITY;
  if (!std::isfinite(info.bounds.max)) shown.bounds.max = INFINITY;
  if (const std::string range = optionBoundsText(shown); !range.empty())
    tip += "\n" + QObject::tr("Range: %1%2").arg(QString::fromStdString(range), suffixOf(info));
  if (isAngle(info)) tip += "\n" + QObject::tr("Shown in degrees, stored in radians");
  tip += "\n" +
         QObject::tr("Used by: %1").arg(QString::fromStdString(optionEngineNames(info.engines)));
  tip += "\n" + QObject::tr("Key: %1").arg(QString::fromStdString(info.key));
  return tip;
}

QWidget* makeOptionField(const OptionInfo& info, const OptionLook& look, QWidget* parent) {
  QWidget* field = nullptr;
  if (info.type == OptionType::Number) {
    field = makeDoubleField(
        {lowEnd(info), highEnd(info), look.step, look.decimals, suffixOf(info), QString()}, 0.0,
        parent);
  } else if (info.type == OptionType::Integer || info.type == OptionType::Count) {
    const double lo = info.type == OptionType::Count ? std::max(0.0, lowEnd(info)) : lowEnd(info);
    field = makeIntField(
        {intEnd(lo), intEnd(highEnd(info)), std::max(1, int(look.step)), suffixOf(info), QString()},
        0, parent);
  } else {
    auto* box = new QComboBox(parent);
    QStringList items = look.labels;
    if (items.isEmpty() && info.type == OptionType::Boolean)
      items = {QObject::tr("Off"), QObject::tr("On")};
    if (items.isEmpty())
      for (const auto& c : info.choices) items << QString::fromStdString(c);
    box->addItems(items);
    guardWheel(box);
    field = box;
  }
  field->setObjectName(QString::fromStdString(info.key));
  field->setToolTip(optionTooltip(info));
  return field;
}

void showOptionValue(QWidget* field, const OptionInfo& info, const nlohmann::json& value) {
  if (auto* d = qobject_cast<QDoubleSpinBox*>(field)) {
    setSilently(d, value.get<double>() * scaleOf(info));
  } else if (auto* i = qobject_cast<QSpinBox*>(field)) {
    setSilently(i, intEnd(value.get<double>()));
  } else if (auto* c = qobject_cast<QComboBox*>(field)) {
    int index = 0;
    if (info.type == OptionType::Boolean) index = value.get<bool>() ? 1 : 0;
    for (std::size_t k = 0; k < info.choices.size(); ++k)
      if (info.choices[k] == value.get<std::string>()) index = static_cast<int>(k);
    setSilently(c, index);
  }
}

nlohmann::json optionFieldValue(const QWidget* field, const OptionInfo& info) {
  if (const auto* d = qobject_cast<const QDoubleSpinBox*>(field)) return d->value() / scaleOf(info);
  if (const auto* i = qobject_cast<const QSpinBox*>(field)) {
    if (info.type == OptionType::Count) return static_cast<std::uint64_t>(std::max(0, i->value()));
    return i->value();
  }
  const int index = qobject_cast<const QComboBox*>(field)->currentIndex();
  if (info.type == OptionType::Boolean) return index == 1;
  return info.choices.at(static_cast<std::size_t>(std::max(0, index)));
}

void onOptionEdited(QWidget* field, QObject* context, std::function<void()> edited) {
  if (auto* d = qobject_cast<QDoubleSpinBox*>(field))
    QObject::connect(d, &QDoubleSpinBox::valueChanged, context, [edited](double) { edited(); });
  else if (auto* i = qobject_cast<QSpinBox*>(field))
    QObject::connect(i, &QSpinBox::valueChanged, context, [edited](int) { edited(); });
  else if (auto* c = qobject_cast<QComboBox*>(field))
    QObject::connect(c, &QComboBox::currentIndexChanged, context, [edited](int) { edited(); });
}

}  // namespace pfslam
