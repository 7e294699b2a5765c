#pragma once
// DatasetPanel: open a dataset folder or file, or the built-in demo world; the recent
// list; a summary of the loaded streams (the text of `pfslam info`); the time range to
// run and the sensor options (LiDAR max range, beam decimation). Changing the range or
// a sensor option emits settingsEdited(): the run restarts with them.
#include <QWidget>

#include "workbench/run_settings.h"

class QDoubleSpinBox;
class QListWidget;
class QPlainTextEdit;
class QSpinBox;

namespace pfslam {

class DatasetPanel : public QWidget {
  Q_OBJECT
 public:
  explicit DatasetPanel(QWidget* parent = nullptr);

  // Writes the form's time range and sensor options into `settings`.
  void applyTo(RunSettings& settings) const;
  // Shows the time range and sensor options of `settings` (no signal).
  void showSettings(const RunSettings& settings);
  void setRecent(const QStringList& paths);
  // Shows what is loaded: its source and summary text.
  void setSummary(const QString& source, const QString& summary);

  QDoubleSpinBox* timeBeginField() const { return timeBegin_; }
  QDoubleSpinBox* timeEndField() const { return timeEnd_; }
  QDoubleSpinBox* maxRangeField() const { return maxRange_; }
  QSpinBox* decimationField() const { return decimation_; }
  QListWidget* recentList() const { return recent_; }
  QPlainTextEdit* summaryView() const { return summary_; }

 signals:
  void openFolderRequested();
  void openFileRequested();
  void demoRequested();
  void recentRequested(const QString& path);
  // The user changed the time range or a sensor option (restart).
  void settingsEdited();

 private:
  QWidget* buildSensorForm();

  QListWidget* recent_;
  QPlainTextEdit* summary_;
  QDoubleSpinBox* timeBegin_;
  QDoubleSpinBox* timeEnd_;
  QDoubleSpinBox* maxRange_;
  QSpinBox* decimation_;
};

}  // namespace pfslam
