#include "panels/parameters_panel.h"

#include <cmath>
#include <numbers>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

#include "common/error.h"
#include "panels/form_fields.h"
#include "panels/option_fields.h"

namespace pfslam {

namespace {

// The first existing folder of slam's preset search path (for the file dialogs).
QString presetFolder() {
  for (const auto& folder : presetSearchPath()) {
    std::error_code error;
    if (std::filesystem::is_directory(folder, error))
      return QString::fromStdString(folder.string());
  }
  return QString();
}
}  // namespace

ParametersPanel::ParametersPanel(QWidget* parent) : QWidget(parent) {
  auto* content = new QWidget;
  auto* column = new QVBoxLayout(content);
  column->addWidget(buildPresetRow());
  column->addWidget(buildFilterGroup());
  column->addWidget(buildMotionGroup());
  column->addWidget(buildCorrelationGroup());
  column->addWidget(buildMapGroup());
  column->addWidget(buildTextureGroup());
  column->addWidget(buildRbpfGroup());
  column->addStretch();
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(scroll);
  refreshForm();
}

QWidget* ParametersPanel::buildPresetRow() {
  auto* box = new QGroupBox(tr("Preset"));
  auto* layout = new QVBoxLayout(box);
  source_ = new QLabel(tr("Built-in defaults"), box);
  source_->setToolTip(tr("The preset the form started from; edits are applied on top"));
  auto* row = new QHBoxLayout;
  auto* load = new QPushButton(tr("Load…"), box);
  auto* save = new QPushButton(tr("Save as…"), box);
  auto* reset = new QPushButton(tr("Reset to default"), box);
  load->setObjectName("presetLoad");
  save->setObjectName("presetSave");
  reset->setObjectName("presetReset");
  load->setToolTip(tr("Load a preset JSON file (resources/presets)"));
  save->setToolTip(tr("Save the form as a preset JSON file"));
  reset->setToolTip(tr("Back to the dataset's default preset"));
  connect(reset, &QPushButton::clicked, this, &ParametersPanel::resetToDefault);
  connect(load, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Load preset"), presetFolder(),
                                                      tr("Presets (*.json)"));
    if (file.isEmpty()) return;
    try {
      loadPreset(file);
    } catch (const std::exception& e) {
      emit presetError(QString::fromUtf8(e.what()));
    }
  });
  connect(save, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getSaveFileName(this, tr("Save preset as"), presetFolder(),
                                                      tr("Presets (*.json)"));
    if (file.isEmpty()) return;
    try {
      savePreset(file);
    } catch (const std::exception& e) {
      emit presetError(QString::fromUtf8(e.what()));
    }
  });
  row->addWidget(load);
  row->addWidget(save);
  row->addWidget(reset);
  layout->addWidget(source_);
  layout->addLayout(row);
  error_ = new QLabel(box);
  error_->setObjectName("parameters.error");
  error_->setWordWrap(true);
  error_->setStyleSheet("color: #b03000; font-weight: bold");
  error_->setVisible(false);
  layout->addWidget(error_);
  return box;
}

QWidget* ParametersPanel::buildFilterGroup() {
  auto* box = new QGroupBox(tr("Particle filter"));
  auto* form = new QFormLayout(box);
  addOption(form, "filter.particles", tr("Particles"), {10, 0, {}});
  particleCost_ = new QLabel(box);
  particleCost_->setObjectName("filter.particles.cost");
  form->addRow(QString(), particleCost_);
  addOption(form, "filter.resampler", tr("Resampling"),
            {0, 0, {tr("Stratified"), tr("Systematic"), tr("Multinomial")}});
  addOption(form, "filter.resampleRatio", tr("Resample below N_eff"), {0.05, 2, {}});
  addOption(form, "filter.estimateRadius", tr("Pose: mean within"), {0.05, 2, {}});
  addOption(form, "filter.skipStationary", tr("Skip scans at a standstill"), {});
  addOption(form, "seed", tr("Random seed"), {1, 0, {}});
  return box;
}

QWidget* ParametersPanel::buildMotionGroup() {
  auto* box = new QGroupBox(tr("Motion noise"));
  auto* form = new QFormLayout(box);
  addOption(form, "motion.sigmaX", tr("σ x"), {0.001, 4, {}});
  addOption(form, "motion.sigmaY", tr("σ y"), {0.001, 4, {}});
  addOption(form, "motion.sigmaTheta", tr("σ θ"), {0.05, 3, {}});
  addOption(form, "motion.alpha1", tr("α1 rot ← rot"), {0.01, 4, {}});
  addOption(form, "motion.alpha2", tr("α2 rot ← trans"), {0.01, 4, {}});
  addOption(form, "motion.alpha3", tr("α3 trans ← trans"), {0.01, 4, {}});
  addOption(form, "motion.alpha4", tr("α4 trans ← rot"), {0.01, 4, {}});
  return box;
}

QWidget* ParametersPanel::buildCorrelationGroup() {
  auto* box = new QGroupBox(tr("Laser-grid correlation"));
  auto* form = new QFormLayout(box);
  addOption(form, "correlation.windowHalfCells", tr("Window half-size"), {1, 0, {}});
  addOption(form, "correlation.yawOffsets", tr("Yaw hypotheses"), {2, 0, {}});
  addOption(form, "correlation.yawStep", tr("Yaw step"), {0.1, 2, {}});
  addOption(form, "correlation.score", tr("Score"),
            {0, 0, {tr("Binary map"), tr("Log-odds"), tr("Smoothed binary")}});
  addOption(form, "correlation.temperature", tr("Softmax temperature"), {0.1, 3, {}});
  addOption(form, "correlation.shiftPenalty", tr("Shift penalty"), {0.5, 2, {}});
  addOption(form, "correlation.yawPenalty", tr("Yaw penalty"), {0.5, 2, {}});
  addOption(form, "correlation.subCellRefine", tr("Sub-cell refinement"), {});
  addOption(form, "correlation.degeneracyRatio", tr("Degenerate below"), {0.05, 2, {}});
  addOption(form, "correlation.wideMatch", tr("Wide recovery"), {});
  addOption(form, "correlation.wideMatchBelow", tr("… when explained below"), {0.05, 2, {}});
  addOption(form, "correlation.wideMinScore", tr("… if its score reaches"), {0.05, 2, {}});
  addOption(form, "correlation.wideLinearWindow", tr("… within ±"), {0.25, 2, {}});
  addOption(form, "correlation.wideAngularWindow", tr("… and ±"), {5.0, 1, {}});
  addOption(form, "correlation.wideRevisitDistance", tr("Loop closing after"), {5.0, 1, {}});
  addOption(form, "correlation.wideOldMap", tr("… on the old map only"), {});
  return box;
}

QWidget* ParametersPanel::buildMapGroup() {
  auto* box = new QGroupBox(tr("Occupancy grid"));
  auto* form = new QFormLayout(box);
  addOption(form, "mapping.resolution", tr("Resolution"), {0.01, 3, {}});
  gridCost_ = new QLabel(box);
  gridCost_->setObjectName("mapping.resolution.cost");
  form->addRow(QString(), gridCost_);
  addOption(form, "mapping.logOddsHit", tr("Log-odds hit"), {0.1, 3, {}});
  addOption(form, "mapping.logOddsMiss", tr("Log-odds miss"), {0.1, 3, {}});
  addOption(form, "mapping.logOddsMin", tr("Clamp min"), {0.5, 3, {}});
  addOption(form, "mapping.logOddsMax", tr("Clamp max"), {0.5, 3, {}});
  addOption(form, "mapping.hitGuardCells", tr("Walls kept before a hit"), {1, 0, {}});
  addOption(form, "mapping.updateDistance", tr("Map update after"), {0.05, 2, {}});
  addOption(form, "mapping.updateAngle", tr("… or turned"), {0.5, 2, {}});
  // Display only (the thresholded view and the exported map): no restart.
  addOption(form, "mapping.occupiedThreshold", tr("Occupied above"), {0.05, 2, {}}, false);
  addOption(form, "mapping.freeThreshold", tr("Free below"), {0.05, 2, {}}, false);
  return box;
}

QWidget* ParametersPanel::buildTextureGroup() {
  auto* box = new QGroupBox(tr("Texture map (RGB-D / stereo)"));
  auto* form = new QFormLayout(box);
  addOption(form, "texture.enabled", tr("Texture"), {});
  addOption(form, "texture.blend", tr("Blend"), {0, 0, {tr("Running mean"), tr("Latest")}});
  addOption(form, "texture.floorHeightMax", tr("Floor below"), {0.05, 2, {}});
  addOption(form, "texture.floorHeightMin", tr("Discard below"), {0.05, 2, {}});
  addOption(form, "texture.maxDepth", tr("Max depth"), {0.5, 1, {}});
  addOption(form, "texture.pixelStride", tr("Pixel stride"), {1, 0, {}});
  addOption(form, "texture.stereoMatcher", tr("Stereo matcher"),
            {0, 0, {tr("SGBM"), tr("Block matching")}});
  return box;
}

void ParametersPanel::addOption(QFormLayout* form, const char* key, const QString& label,
                                const OptionLook& look, bool restart) {
  const OptionField<SlamOptions>* option = slamOptionTable().find(key);
  if (!option) throw std::logic_error(std::string("no option ") + key + " in the schema");
  QWidget* field = makeOptionField(option->info, look, this);
  addTracked(
      form, label,
      {QString::fromUtf8(key), field, nullptr, nullptr, restart,
       [option](const SlamOptions& a, const SlamOptions& b) {
         return option->get(a) == option->get(b);
       },
       [option](SlamOptions& to, const SlamOptions& from) { option->set(to, option->get(from)); }});
  onOptionEdited(field, this, [this, option, field, restart] {
    applyEdit(*option, optionFieldValue(field, option->info), restart);
  });
  loaders_.push_back(
      [this, option, field] { showOptionValue(field, option->info, option->get(options_)); });
}

void ParametersPanel::applyEdit(const OptionField<SlamOptions>& option, const nlohmann::json& value,
                                bool restart) {
  // The same validation as a preset or --set: the whole form parsed with the new value.
  nlohmann::json document = toJson(options_);
  std::string pointer = "/" + option.info.key;
  std::replace(pointer.begin(), pointer.end(), '.', '/');
  document[nlohmann::json::json_pointer(pointer)] = value;
  try {
    options_ = parseSlamOptions(document);
  } catch (const ConfigError& e) {
    error_->setText(QString::fromUtf8(e.what()));
    error_->setVisible(true);
    refreshForm();  // the field shows the value still in force
    emit editRejected(error_->text());
    return;
  }
  error_->clear();
  error_->setVisible(false);
  changed(restart);
}

void ParametersPanel::addTracked(QFormLayout* form, const QString& label, TrackedField tracked) {
  auto* row = new QWidget(this);
  auto* line = new QHBoxLayout(row);
  line->setContentsMargins(0, 0, 0, 0);
  line->addWidget(tracked.field, 1);
  auto* reset = new QToolButton(row);
  reset->setObjectName(tracked.key + "/reset");
  reset->setText(QString::fromUtf8("\u21BA"));  // ↺
  reset->setAutoRaise(true);
  reset->setToolTip(tr("Changed from the preset: click to restore the preset's value"));
  reset->setVisible(false);
  // Keeps the row height when hidden: the form does not jump as fields are edited.
  QSizePolicy policy = reset->sizePolicy();
  policy.setRetainSizeWhenHidden(true);
  reset->setSizePolicy(policy);
  line->addWidget(reset);
  auto* text = new QLabel(label, this);
  form->addRow(text, row);
  tracked.label = text;
  tracked.reset = reset;
  const QString key = tracked.key;
  connect(reset, &QToolButton::clicked, this, [this, key] { resetField(key); });
  tracked_.push_back(std::move(tracked));
}

void ParametersPanel::updateMarks() {
  for (const TrackedField& t : tracked_) {
    const bool edited = !t.same(options_, preset_);
    QFont font = t.label->font();
    font.setBold(edited);
    t.label->setFont(font);
    t.reset->setVisible(edited);
  }
  showSource();
}

void ParametersPanel::showSource() {
  const QString name =
      presetName_.isEmpty() ? tr("Built-in defaults") : tr("Preset: %1").arg(presetName_);
  source_->setText(editedKeys().isEmpty() ? name : tr("%1 (modified)").arg(name));
}

QStringList ParametersPanel::editedKeys() const {
  QStringList keys;
  for (const TrackedField& t : tracked_)
    if (!t.same(options_, preset_)) keys << t.key;
  return keys;
}

void ParametersPanel::resetField(const QString& key) {
  const auto it = std::find_if(tracked_.begin(), tracked_.end(),
                               [&](const TrackedField& t) { return t.key == key; });
  if (it == tracked_.end() || it->same(options_, preset_)) return;
  it->copy(options_, preset_);
  refreshForm();
  changed(it->restart);
}

QStringList ParametersPanel::setPresetKeepingEdits(const SlamOptions& preset,
                                                   const QString& source) {
  SlamOptions merged = preset;
  QStringList kept;
  for (const TrackedField& t : tracked_) {
    if (t.same(options_, preset_)) continue;
    t.copy(merged, options_);
    kept << t.key;
  }
  preset_ = preset;
  options_ = merged;
  presetName_ = source;
  refreshForm();
  return kept;
}

void ParametersPanel::refreshForm() {
  for (const auto& load : loaders_) load();
  updateMarks();
}

void ParametersPanel::changed(bool restart) {
  updateMarks();
  emit optionsChanged(options_, restart);
}

void ParametersPanel::setOptions(const SlamOptions& options, const QString& source) {
  options_ = options;
  preset_ = options;
  presetName_ = source;
  refreshForm();
}

void ParametersPanel::loadPreset(const QString& file) {
  std::vector<std::string> renamed;  // keys of an older preset, migrated: said, not fatal
  setOptions(loadSlamOptions(file.toStdString(), &renamed), QFileInfo(file).fileName());
  emit presetApplied();
  changed(true);
  QStringList warnings;
  for (const auto& w : renamed) warnings << QString::fromStdString(w);
  if (!warnings.isEmpty()) emit presetError(warnings.join("; "));
}

void ParametersPanel::savePreset(const QString& file) const {
  saveSlamOptions(file.toStdString(), options_);
}

void ParametersPanel::resetToDefault() {
  try {
    loadPreset(QString::fromStdString(findPreset(defaultPreset_.toStdString()).string()));
  } catch (const Error& e) {
    // No shipped preset for this dataset family: the built-in defaults.
    setOptions(SlamOptions{}, QString());
    emit presetApplied();
    changed(true);
    emit presetError(QString::fromUtf8(e.what()));
  }
}

QWidget* ParametersPanel::field(const QString& key) const {
  return findChild<QWidget*>(key);
}

void ParametersPanel::setCostText(const QString& text, bool warn) {
  for (QLabel* label : {particleCost_, gridCost_}) {
    label->setText(text);
    label->setStyleSheet(warn ? "color: #b03000; font-weight: bold" : "color: palette(mid)");
  }
}

}  // namespace pfslam
