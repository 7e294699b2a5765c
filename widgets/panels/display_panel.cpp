#include "panels/display_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include <algorithm>

#include "panels/form_fields.h"
#include "scene/engine_labels.h"
#include "slam/engine_factory.h"

namespace pfslam {

DisplayPanel::DisplayPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(buildComparisonGroup());
  auto* gridBox = new QGroupBox(tr("Grid"), this);
  auto* form = new QFormLayout(gridBox);
  gridStyle_ = new QComboBox(gridBox);
  gridStyle_->addItem(tr("Probability (grey levels)"));
  gridStyle_->addItem(tr("Thresholded (free / unknown / occupied)"));
  gridStyle_->setToolTip(
      tr("Probability: grey level 1 − p(occupied). Thresholded: white "
         "below the free threshold, black above the occupied threshold "
         "(Parameters → Map), grey between"));
  textureOpacity_ = makeDoubleField({0.0, 1.0, 0.1, 2, QString(),
                                     tr("Opacity of the texture map over the grid "
                                        "(0 = invisible, 1 = opaque)")},
                                    options_.textureOpacity, gridBox);
  form->addRow(tr("Style"), gridStyle_);
  form->addRow(tr("Texture opacity"), textureOpacity_);
  layout->addWidget(gridBox);
  connect(gridStyle_, &QComboBox::currentIndexChanged, this, [this](int) { syncFromForm(); });
  connect(textureOpacity_, &QDoubleSpinBox::valueChanged, this, [this](double) { syncFromForm(); });

  auto* layersBox = new QGroupBox(tr("Layers"), this);
  layersLayout_ = new QVBoxLayout(layersBox);
  layout->addWidget(layersBox);
  addLayer(tr("Occupancy grid"), tr("The particle filter's map"), &SceneOptions::showGrid);
  addLayer(tr("Texture"), tr("Floor colours from RGB-D or stereo, when the dataset has images"),
           &SceneOptions::showTexture);
  addLayer(tr("Particles"), tr("Particle poses, coloured by weight"), &SceneOptions::showParticles);
  addLayer(tr("Weight colour bar"), tr("Scale of the particle weight colours"),
           &SceneOptions::showWeightBar);
  addLayer(tr("Main trajectory"),
           tr("The main engine's trajectory (particle filter: the best particle's, red)"),
           &SceneOptions::showPfTrajectory);
  addLayer(tr("Comparison trajectory"),
           tr("The comparison engine's trajectory (dead reckoning: odometry only, no "
              "correction, blue)"),
           &SceneOptions::showDrTrajectory);
  addLayer(tr("Ground truth"), tr("Reference trajectory of simulated runs (green)"),
           &SceneOptions::showGroundTruth);
  addLayer(tr("Current scan"), tr("End points of the latest scan at the best pose (orange)"),
           &SceneOptions::showScan);
  addLayer(tr("Robot"), tr("The robot at its best pose"), &SceneOptions::showRobot);
  addLayer(tr("Legend"), tr("Colour legend of the layers"), &SceneOptions::showLegend);
  addLayer(tr("Scale bar"), tr("A bar of known length in metres"), &SceneOptions::showScaleBar);
  layout->addStretch();
}

QWidget* DisplayPanel::buildComparisonGroup() {
  auto* box = new QGroupBox(tr("Comparison"), this);
  auto* form = new QFormLayout(box);
  primary_ = new QComboBox(box);
  comparison_ = new QComboBox(box);
  layout_ = new QComboBox(box);
  primary_->setObjectName("primaryEngine");
  comparison_->setObjectName("comparisonEngine");
  layout_->setObjectName("comparisonLayout");
  comparison_->addItem(tr("None"), QString());
  for (const std::string& name : engineNames()) {
    const QString id = QString::fromStdString(name);
    const QString text = QString("%1 (%2)").arg(QString::fromStdString(engineLabel(name)), id);
    primary_->addItem(text, id);
    comparison_->addItem(text, id);
  }
  primary_->setToolTip(
      tr("The engine whose map, particles and scan are shown (the right map side by side). "
         "Changing it restarts the run"));
  comparison_->setToolTip(
      tr("A second engine run over the same events: its trajectory over the main map, or "
         "its own map on the left side by side. Changing it restarts the run"));
  layout_->addItem(tr("Overlay (one map)"));
  layout_->addItem(tr("Side by side (linked views)"));
  layout_->setToolTip(
      tr("Overlay: the comparison trajectory on the main map. Side by side: "
         "each engine on its own map, pan and zoom linked (C)"));
  showEngines("pf", "dr");
  const auto emitEngines = [this](int) {
    // The same engine twice is no comparison: the other box gives way.
    if (comparisonEngine() == primaryEngine()) setSilently(comparison_, 0);
    emit enginesChanged(primaryEngine(), comparisonEngine());
  };
  connect(primary_, &QComboBox::currentIndexChanged, this, emitEngines);
  connect(comparison_, &QComboBox::currentIndexChanged, this, emitEngines);
  connect(layout_, &QComboBox::currentIndexChanged, this,
          [this](int index) { emit sideBySideChanged(index == 1); });
  form->addRow(tr("Main engine"), primary_);
  form->addRow(tr("Compare with"), comparison_);
  form->addRow(tr("Layout"), layout_);
  engineNote_ = new QLabel(box);
  engineNote_->setObjectName("engineNote");
  engineNote_->setWordWrap(true);
  engineNote_->hide();
  form->addRow(engineNote_);
  return box;
}

void DisplayPanel::setUnavailableEngines(const std::vector<std::pair<QString, QString>>& reasons) {
  QStringList lines;
  for (QComboBox* box : {primary_, comparison_}) {
    auto* model = qobject_cast<QStandardItemModel*>(box->model());
    for (int i = 0; i < box->count(); ++i) {
      QStandardItem* item = model ? model->item(i) : nullptr;
      if (!item) continue;
      const QString id = box->itemData(i).toString();
      const auto it = std::find_if(reasons.begin(), reasons.end(),
                                   [&](const auto& r) { return r.first == id; });
      item->setEnabled(it == reasons.end());
      item->setToolTip(it == reasons.end() ? QString() : it->second);
    }
  }
  for (const auto& [id, reason] : reasons) lines << tr("%1: %2").arg(id, reason);
  engineNote_->setText(lines.isEmpty() ? QString()
                                       : tr("Not available — %1").arg(lines.join("; ")));
  engineNote_->setVisible(!lines.isEmpty());
}

void DisplayPanel::showEngines(const QString& primary, const QString& comparison) {
  const int p = primary_->findData(primary);
  const int c = comparison_->findData(comparison);
  setSilently(primary_, p >= 0 ? p : 0);
  setSilently(comparison_, c >= 0 ? c : 0);
}

QString DisplayPanel::primaryEngine() const {
  return primary_->currentData().toString();
}

QString DisplayPanel::comparisonEngine() const {
  return comparison_->currentData().toString();
}

void DisplayPanel::showSideBySide(bool sideBySide) {
  setSilently(layout_, sideBySide ? 1 : 0);
}

void DisplayPanel::addLayer(const QString& name, const QString& tooltip,
                            bool SceneOptions::*member) {
  auto* box = new QCheckBox(name, this);
  box->setObjectName(name);
  box->setToolTip(tooltip);
  box->setChecked(options_.*member);
  connect(box, &QCheckBox::toggled, this, [this](bool) { syncFromForm(); });
  layersLayout_->addWidget(box);
  layers_.emplace_back(box, member);
}

QCheckBox* DisplayPanel::layerBox(const QString& name) const {
  for (const auto& [box, member] : layers_)
    if (box->text() == name) return box;
  return nullptr;
}

void DisplayPanel::setSceneOptions(const SceneOptions& options) {
  options_ = options;
  setSilently(gridStyle_, options.gridStyle == GridStyle::Thresholded ? 1 : 0);
  setSilently(textureOpacity_, options.textureOpacity);
  for (const auto& [box, member] : layers_) {
    const QSignalBlocker block(box);
    box->setChecked(options.*member);
  }
  emit sceneOptionsChanged(options_);
}

void DisplayPanel::syncFromForm() {
  options_.gridStyle =
      gridStyle_->currentIndex() == 1 ? GridStyle::Thresholded : GridStyle::Probability;
  options_.textureOpacity = textureOpacity_->value();
  for (const auto& [box, member] : layers_) options_.*member = box->isChecked();
  emit sceneOptionsChanged(options_);
}

}  // namespace pfslam
