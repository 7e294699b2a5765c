#pragma once
// RunsPanel: the run history of the open project folder (core/runs/run_store.h) — every
// run that reached its end, with its map thumbnail, engines and seed, dataset, time and
// main error — and the A/B comparison: any two runs chosen as A and B are overlaid on
// the map (trajectories) and in the Error plot (comparisonChanged), with their scores
// side by side (A, B, B − A). A run's parameters can be re-applied to the Parameters
// panel (applyRequested); runs can be deleted. New runs are saved to the project
// folder as they arrive (addRun), so they are there when the project is opened again.
#include <QString>
#include <QWidget>

#include <vector>

#include "runs/run_record.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace pfslam {

class RunsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit RunsPanel(QWidget* parent = nullptr);

  // Shows the runs of `dir` (created when absent); bad run folders are reported through
  // problem(). A/B are cleared.
  void openProject(const QString& dir);
  const QString& projectDir() const { return project_; }
  // Saves `record` with its thumbnail (PNG bytes, may be empty) to the project and lists
  // it (selected). False, with problem(), when it could not be written.
  bool addRun(RunRecord record, const QByteArray& thumbnailPng);

  const std::vector<RunRecordPtr>& runs() const { return runs_; }
  // Chooses run `index` (in runs()) as A or B; -1 = none.
  void setA(int index);
  void setB(int index);
  RunRecordPtr runA() const;
  RunRecordPtr runB() const;

  QTableWidget* table() const { return table_; }
  QTableWidget* scoresTable() const { return scores_; }
  QComboBox* aBox() const { return a_; }
  QComboBox* bBox() const { return b_; }
  QPushButton* applyButton() const { return apply_; }
  QPushButton* deleteButton() const { return delete_; }
  // The run selected in the table (null when none).
  RunRecordPtr selectedRun() const;

 signals:
  void comparisonChanged(pfslam::RunRecordPtr a, pfslam::RunRecordPtr b);
  void applyRequested(pfslam::RunRecordPtr run);
  void openProjectRequested();
  void problem(const QString& message);

 private:
  void refill();
  void refillChoosers();
  void updateScores();
  void onChoice();
  void deleteSelected();

  QString project_;
  std::vector<RunRecordPtr> runs_;
  QLabel* projectLabel_;
  QTableWidget* table_;
  QComboBox* a_;
  QComboBox* b_;
  QTableWidget* scores_;
  QPushButton* apply_;
  QPushButton* delete_;
};

// The run's main error for lists: its primary engine's relations error (m) or, with
// ground truth, its ATE RMSE (m); NaN when it has neither.
double mainError(const RunRecord& run);

}  // namespace pfslam
