#include "panels/display_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "panels/form_fields.h"

namespace pfslam {

DisplayPanel::DisplayPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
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
  addLayer(tr("PF trajectory"), tr("Best particle's trajectory (red)"),
           &SceneOptions::showPfTrajectory);
  addLayer(tr("DR trajectory"), tr("Dead reckoning: odometry only, no correction (blue)"),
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
