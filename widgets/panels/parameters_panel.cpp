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

namespace pfslam {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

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
  return box;
}

QWidget* ParametersPanel::buildFilterGroup() {
  auto* box = new QGroupBox(tr("Particle filter"));
  auto* form = new QFormLayout(box);
  addInt(
      form, "filter.particles", tr("Particles"),
      {1, 100000, 10, tr(" particles"),
       tr("Number of particles N: more particles cover more pose hypotheses, each step "
          "costs proportionally more")},
      [](const SlamOptions& o) { return static_cast<long long>(o.filter.particles); },
      [](SlamOptions& o, long long v) { o.filter.particles = static_cast<std::size_t>(v); });
  particleCost_ = new QLabel(box);
  particleCost_->setObjectName("filter.particles.cost");
  form->addRow(QString(), particleCost_);
  addChoice(
      form, "filter.resampler", tr("Resampling"),
      {tr("Stratified"), tr("Systematic"), tr("Multinomial")},
      tr("How particles are redrawn in proportion to their weights: stratified and "
         "systematic draw one uniform per stratum (low variance); multinomial draws "
         "independently"),
      [](const SlamOptions& o) { return static_cast<int>(o.filter.resampler); },
      [](SlamOptions& o, int i) { o.filter.resampler = static_cast<ResampleMethod>(i); });
  addDouble(form, "filter.resampleRatio", tr("Resample below N_eff"),
            {0.0, 1.0, 0.05, 2, tr(" × N"),
             tr("Resample when the effective sample size N_eff = 1/Σw² falls below this "
                "fraction of N (0 = never, 1 = every scan)")},
            [](SlamOptions& o) -> double& { return o.filter.resampleRatio; });
  addInt(
      form, "seed", tr("Random seed"),
      {0, 2147483647, 1, QString(),
       tr("Seed of the particles' random streams: a seeded run is repeatable")},
      [](const SlamOptions& o) { return static_cast<long long>(o.seed); },
      [](SlamOptions& o, long long v) { o.seed = static_cast<std::uint64_t>(v); });
  return box;
}

QWidget* ParametersPanel::buildMotionGroup() {
  auto* box = new QGroupBox(tr("Motion noise"));
  auto* form = new QFormLayout(box);
  addDouble(form, "motion.sigmaX", tr("σ x"),
            {0.0, 1.0, 0.001, 4, tr(" m"),
             tr("Standard deviation of additive noise along the particle's heading, metres "
                "per motion event")},
            [](SlamOptions& o) -> double& { return o.motion.sigmaX; });
  addDouble(form, "motion.sigmaY", tr("σ y"),
            {0.0, 1.0, 0.001, 4, tr(" m"),
             tr("Standard deviation of additive noise across the heading, metres per motion "
                "event")},
            [](SlamOptions& o) -> double& { return o.motion.sigmaY; });
  addDouble(
      form, "motion.sigmaTheta", tr("σ θ"),
      {0.0, 30.0, 0.05, 3, tr(" °"),
       tr("Standard deviation of additive heading noise per motion event (shown in "
          "degrees, stored in radians)")},
      [](SlamOptions& o) -> double& { return o.motion.sigmaTheta; }, true, 1.0 / kDeg);
  const QString odometryModel = tr(" (odometry motion model, Thrun et al. 2005 §5.4)");
  addDouble(form, "motion.alpha1", tr("α1 rot ← rot"),
            {0.0, 10.0, 0.01, 4, tr(" rad²/rad²"),
             tr("Rotation noise variance per squared rotation") + odometryModel},
            [](SlamOptions& o) -> double& { return o.motion.alpha1; });
  addDouble(form, "motion.alpha2", tr("α2 rot ← trans"),
            {0.0, 10.0, 0.01, 4, tr(" rad²/m²"),
             tr("Rotation noise variance per squared translation") + odometryModel},
            [](SlamOptions& o) -> double& { return o.motion.alpha2; });
  addDouble(form, "motion.alpha3", tr("α3 trans ← trans"),
            {0.0, 10.0, 0.01, 4, tr(" m²/m²"),
             tr("Translation noise variance per squared translation") + odometryModel},
            [](SlamOptions& o) -> double& { return o.motion.alpha3; });
  addDouble(form, "motion.alpha4", tr("α4 trans ← rot"),
            {0.0, 10.0, 0.01, 4, tr(" m²/rad²"),
             tr("Translation noise variance per squared rotation") + odometryModel},
            [](SlamOptions& o) -> double& { return o.motion.alpha4; });
  return box;
}

QWidget* ParametersPanel::buildCorrelationGroup() {
  auto* box = new QGroupBox(tr("Laser-grid correlation"));
  auto* form = new QFormLayout(box);
  addInt(
      form, "correlation.windowHalfCells", tr("Window half-size"),
      {0, 20, 1, tr(" cells"),
       tr("k: each particle tries every shift of a (2k+1)×(2k+1) cell neighbourhood "
          "(k = 4: 9×9) and moves to the best one")},
      [](const SlamOptions& o) { return static_cast<long long>(o.correlation.windowHalfCells); },
      [](SlamOptions& o, long long v) { o.correlation.windowHalfCells = static_cast<int>(v); });
  addInt(
      form, "correlation.yawOffsets", tr("Yaw hypotheses"),
      {1, 41, 2, tr(" offsets"), tr("Number of headings tried, centred on the particle's own")},
      [](const SlamOptions& o) { return static_cast<long long>(o.correlation.yawOffsets); },
      [](SlamOptions& o, long long v) { o.correlation.yawOffsets = static_cast<int>(v); });
  addDouble(
      form, "correlation.yawStep", tr("Yaw step"),
      {0.0, 10.0, 0.1, 2, tr(" °"),
       tr("Angle between consecutive yaw hypotheses (shown in degrees, stored in "
          "radians)")},
      [](SlamOptions& o) -> double& { return o.correlation.yawStep; }, true, 1.0 / kDeg);
  addChoice(
      form, "correlation.score", tr("Score"),
      {tr("Binary map"), tr("Log-odds"), tr("Smoothed binary")},
      tr("Correlation score: count of scan endpoints on occupied cells, the sum of their "
         "log-odds, or the smoothed binary map (2 on occupied cells, 1 next to them)"),
      [](const SlamOptions& o) { return static_cast<int>(o.correlation.score); },
      [](SlamOptions& o, int i) { o.correlation.score = static_cast<CorrelationScore>(i); });
  addDouble(form, "correlation.temperature", tr("Softmax temperature"),
            {0.001, 1000.0, 0.1, 3, tr(" score units"),
             tr("Weights are multiplied by softmax(score / temperature): smaller values make "
                "the weights peakier (fewer effective particles)")},
            [](SlamOptions& o) -> double& { return o.correlation.temperature; });
  addDouble(form, "correlation.shiftPenalty", tr("Shift penalty"),
            {0.0, 1000.0, 0.5, 2, tr(" score/cell²"),
             tr("Motion prior: a shift of (dx, dy) cells loses shiftPenalty·(dx²+dy²) score, "
                "so flat correlations (corridors) do not drag particles (0 = the reports' "
                "plain maximum)")},
            [](SlamOptions& o) -> double& { return o.correlation.shiftPenalty; });
  addDouble(form, "correlation.yawPenalty", tr("Yaw penalty"),
            {0.0, 1000.0, 0.5, 2, tr(" score/step²"),
             tr("Motion prior on the heading: a yaw offset of n steps loses yawPenalty·n² "
                "score (0 = none)")},
            [](SlamOptions& o) -> double& { return o.correlation.yawPenalty; });
  addChoice(
      form, "correlation.subCellRefine", tr("Sub-cell refinement"), {tr("Off"), tr("On")},
      tr("Fit a parabola to the score around the best cell and yaw and move the particle to "
         "its peak (within ±½ cell / ±½ yaw step) instead of the lattice point"),
      [](const SlamOptions& o) { return o.correlation.subCellRefine ? 1 : 0; },
      [](SlamOptions& o, int i) { o.correlation.subCellRefine = i == 1; });
  return box;
}

QWidget* ParametersPanel::buildMapGroup() {
  auto* box = new QGroupBox(tr("Occupancy grid"));
  auto* form = new QFormLayout(box);
  addDouble(form, "mapping.resolution", tr("Resolution"),
            {0.005, 1.0, 0.01, 3, tr(" m/cell"), tr("Side of one grid cell, metres")},
            [](SlamOptions& o) -> double& { return o.mapping.resolution; });
  gridCost_ = new QLabel(box);
  gridCost_->setObjectName("mapping.resolution.cost");
  form->addRow(QString(), gridCost_);
  addDouble(form, "mapping.logOddsHit", tr("Log-odds hit"),
            {0.0, 10.0, 0.1, 3, tr(" (log-odds)"),
             tr("Added to the cell at a beam's end point (ln 4 ≈ 1.386: p(hit|occupied) = "
                "0.8)")},
            [](SlamOptions& o) -> double& { return o.mapping.logOddsHit; });
  addDouble(form, "mapping.logOddsMiss", tr("Log-odds miss"),
            {0.0, 10.0, 0.1, 3, tr(" (log-odds)"),
             tr("Subtracted from every cell a beam passes through")},
            [](SlamOptions& o) -> double& { return o.mapping.logOddsMiss; });
  addDouble(form, "mapping.logOddsMin", tr("Clamp min"),
            {-100.0, 0.0, 0.5, 3, tr(" (log-odds)"),
             tr("Lower clamp of a cell's log-odds (keeps cells able to change back)")},
            [](SlamOptions& o) -> double& { return o.mapping.logOddsMin; });
  addDouble(form, "mapping.logOddsMax", tr("Clamp max"),
            {0.0, 100.0, 0.5, 3, tr(" (log-odds)"), tr("Upper clamp of a cell's log-odds")},
            [](SlamOptions& o) -> double& { return o.mapping.logOddsMax; });
  addDouble(form, "mapping.updateDistance", tr("Map update after"),
            {0.0, 10.0, 0.05, 2, tr(" m"),
             tr("Integrate a scan into the map only after the best particle has travelled "
                "this far since the last integration (0 = every scan)")},
            [](SlamOptions& o) -> double& { return o.mapping.updateDistance; });
  addDouble(
      form, "mapping.updateAngle", tr("… or turned"),
      {0.0, 180.0, 0.5, 2, tr(" °"),
       tr("… or turned this much (shown in degrees, stored in radians; 0 = every scan)")},
      [](SlamOptions& o) -> double& { return o.mapping.updateAngle; }, true, 1.0 / kDeg);
  addDouble(
      form, "mapping.occupiedThreshold", tr("Occupied above"),
      {0.5, 1.0, 0.05, 2, tr(" p"),
       tr("Cells with occupancy probability above are occupied in the thresholded view "
          "and the exported map (display only: no restart)")},
      [](SlamOptions& o) -> double& { return o.mapping.occupiedThreshold; }, false);
  addDouble(
      form, "mapping.freeThreshold", tr("Free below"),
      {0.0, 0.5, 0.05, 2, tr(" p"),
       tr("Cells with occupancy probability below are free in the thresholded view and "
          "the exported map (display only: no restart)")},
      [](SlamOptions& o) -> double& { return o.mapping.freeThreshold; }, false);
  return box;
}

QWidget* ParametersPanel::buildTextureGroup() {
  auto* box = new QGroupBox(tr("Texture map (RGB-D / stereo)"));
  auto* form = new QFormLayout(box);
  addChoice(
      form, "texture.enabled", tr("Texture"), {tr("Off"), tr("On")},
      tr("Colour the floor cells from the dataset's camera frames (when it has any)"),
      [](const SlamOptions& o) { return o.texture.enabled ? 1 : 0; },
      [](SlamOptions& o, int i) { o.texture.enabled = i == 1; });
  addChoice(
      form, "texture.blend", tr("Blend"), {tr("Running mean"), tr("Latest")},
      tr("Per cell: the mean of every colour sample, or the latest sample"),
      [](const SlamOptions& o) { return static_cast<int>(o.texture.blend); },
      [](SlamOptions& o, int i) { o.texture.blend = static_cast<TextureOptions::Blend>(i); });
  addDouble(form, "texture.floorHeightMax", tr("Floor below"),
            {-1.0, 2.0, 0.05, 2, tr(" m"),
             tr("Points lower than this height above the ground (body z) count as floor")},
            [](SlamOptions& o) -> double& { return o.texture.floorHeightMax; });
  addDouble(form, "texture.floorHeightMin", tr("Discard below"),
            {-2.0, 1.0, 0.05, 2, tr(" m"), tr("Points lower than this are noise and dropped")},
            [](SlamOptions& o) -> double& { return o.texture.floorHeightMin; });
  addDouble(form, "texture.maxDepth", tr("Max depth"),
            {0.5, 100.0, 0.5, 1, tr(" m"), tr("Points farther along the optical axis are dropped")},
            [](SlamOptions& o) -> double& { return o.texture.maxDepth; });
  addInt(
      form, "texture.pixelStride", tr("Pixel stride"),
      {1, 16, 1, tr(" px"), tr("Use every n-th image pixel in each direction (faster)")},
      [](const SlamOptions& o) { return static_cast<long long>(o.texture.pixelStride); },
      [](SlamOptions& o, long long v) { o.texture.pixelStride = static_cast<int>(v); });
  addChoice(
      form, "texture.stereoMatcher", tr("Stereo matcher"), {tr("SGBM"), tr("Block matching")},
      tr("OpenCV disparity: semi-global (better) or block matching (faster)"),
      [](const SlamOptions& o) { return static_cast<int>(o.texture.stereoMatcher); },
      [](SlamOptions& o, int i) {
        o.texture.stereoMatcher = static_cast<TextureOptions::StereoMatcher>(i);
      });
  return box;
}

void ParametersPanel::addDouble(QFormLayout* form, const QString& key, const QString& label,
                                const DoubleFieldSpec& spec, DoubleRef ref, bool restart,
                                double displayScale) {
  auto* box = makeDoubleField(spec, ref(options_) * displayScale, this);
  box->setObjectName(key);
  addTracked(form, label,
             {key, box, nullptr, nullptr, restart,
              [ref](const SlamOptions& a, const SlamOptions& b) {
                // ref() only names the member; reading through it does not modify.
                return ref(const_cast<SlamOptions&>(a)) == ref(const_cast<SlamOptions&>(b));
              },
              [ref](SlamOptions& to, const SlamOptions& from) {
                ref(to) = ref(const_cast<SlamOptions&>(from));
              }});
  connect(box, &QDoubleSpinBox::valueChanged, this, [this, ref, restart, displayScale](double v) {
    ref(options_) = v / displayScale;
    changed(restart);
  });
  loaders_.push_back(
      [this, box, ref, displayScale] { setSilently(box, ref(options_) * displayScale); });
}

void ParametersPanel::addInt(QFormLayout* form, const QString& key, const QString& label,
                             const IntFieldSpec& spec, IntGet get, IntSet set) {
  auto* box = makeIntField(spec, static_cast<int>(get(options_)), this);
  box->setObjectName(key);
  addTracked(form, label,
             {key, box, nullptr, nullptr, true,
              [get](const SlamOptions& a, const SlamOptions& b) { return get(a) == get(b); },
              [get, set](SlamOptions& to, const SlamOptions& from) { set(to, get(from)); }});
  connect(box, &QSpinBox::valueChanged, this, [this, set](int v) {
    set(options_, v);
    changed(true);
  });
  loaders_.push_back([this, box, get] { setSilently(box, static_cast<int>(get(options_))); });
}

void ParametersPanel::addChoice(QFormLayout* form, const QString& key, const QString& label,
                                const QStringList& items, const QString& tooltip,
                                std::function<int(const SlamOptions&)> get,
                                std::function<void(SlamOptions&, int)> set) {
  auto* box = new QComboBox(this);
  box->addItems(items);
  box->setObjectName(key);
  box->setToolTip(tooltip);
  guardWheel(box);
  addTracked(form, label,
             {key, box, nullptr, nullptr, true,
              [get](const SlamOptions& a, const SlamOptions& b) { return get(a) == get(b); },
              [get, set](SlamOptions& to, const SlamOptions& from) { set(to, get(from)); }});
  connect(box, &QComboBox::currentIndexChanged, this, [this, set](int i) {
    set(options_, i);
    changed(true);
  });
  loaders_.push_back([this, box, get] { setSilently(box, get(options_)); });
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
  setOptions(loadSlamOptions(file.toStdString()), QFileInfo(file).fileName());
  emit presetApplied();
  changed(true);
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
