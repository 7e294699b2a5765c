#pragma once
// DisplayPanel: what the map views show — grid style (probability or thresholded),
// layer visibility, texture opacity, and the side-by-side / overlay comparison layout.
// Every change applies at once to the views and never restarts the run.
#include <utility>
#include <vector>

#include <QWidget>

#include "scene/scene_options.h"

class QCheckBox;
class QComboBox;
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

 signals:
  void sceneOptionsChanged(const pfslam::SceneOptions& options);

 private:
  void addLayer(const QString& name, const QString& tooltip, bool SceneOptions::*member);
  void syncFromForm();

  SceneOptions options_;
  QComboBox* gridStyle_;
  QDoubleSpinBox* textureOpacity_;
  QVBoxLayout* layersLayout_;
  std::vector<std::pair<QCheckBox*, bool SceneOptions::*>> layers_;
};

}  // namespace pfslam
