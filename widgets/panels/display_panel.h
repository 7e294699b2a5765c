#pragma once
// DisplayPanel: what the map views show — the comparison (which two engines, overlaid
// or side by side), grid style (probability or thresholded), layer visibility and
// texture opacity. Display changes apply at once and never restart the run; choosing
// other engines does (enginesChanged).
#include <utility>
#include <vector>

#include <QWidget>

#include "scene/scene_options.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QDoubleSpinBox;
class QVBoxLayout;

namespace pfslam {

class DisplayPanel : public QWidget {
  Q_OBJECT
 public:
  explicit DisplayPanel(QWidget* parent = nullptr);

  SceneOptions sceneOptions() const { return options_; }
  void setSceneOptions(const SceneOptions& options);
  QCheckBox* layerBox(const QString& name) const;
  QComboBox* gridStyleBox() const { return gridStyle_; }

  // The engines offered are slam's engineNames() (an engine registered there appears
  // here). Shows `primary` and `comparison` (empty = none) without a signal.
  void showEngines(const QString& primary, const QString& comparison);
  QString primaryEngine() const;
  QString comparisonEngine() const;  // empty: none
  void showSideBySide(bool sideBySide);
  // Engines that cannot run on the open dataset (name → reason, e.g. pf → "no LiDAR
  // stream in this dataset"): their entries are greyed out with the reason as tooltip
  // and a line under the boxes says it; an empty map enables them all.
  void setUnavailableEngines(const std::vector<std::pair<QString, QString>>& reasons);
  QLabel* engineNote() const { return engineNote_; }
  QComboBox* primaryEngineBox() const { return primary_; }
  QComboBox* comparisonEngineBox() const { return comparison_; }
  QComboBox* layoutBox() const { return layout_; }

 signals:
  void sceneOptionsChanged(const pfslam::SceneOptions& options);
  // The user chose other engines (the run restarts with them).
  void enginesChanged(const QString& primary, const QString& comparison);
  void sideBySideChanged(bool sideBySide);

 private:
  QWidget* buildComparisonGroup();
  void addLayer(const QString& name, const QString& tooltip, bool SceneOptions::*member);
  void syncFromForm();

  SceneOptions options_;
  QComboBox* primary_ = nullptr;
  QComboBox* comparison_ = nullptr;
  QComboBox* layout_ = nullptr;
  QLabel* engineNote_ = nullptr;
  QComboBox* gridStyle_;
  QDoubleSpinBox* textureOpacity_;
  QVBoxLayout* layersLayout_;
  std::vector<std::pair<QCheckBox*, bool SceneOptions::*>> layers_;
};

}  // namespace pfslam
