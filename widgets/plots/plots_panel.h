#pragma once
// PlotsPanel: the run's figures as scene's vtkChartXY charts through the VTK bridge, one
// tab each — N_eff over time with resampling marked (and rbpf's adaptive odometry-prior
// scale when it is on), the weight histogram of the shown step, wall time per step and
// phase, and the error: against the ground truth (both engines, simulated runs) or,
// when the dataset has a relations file (CARMEN logs), the relations error per relation
// with its mean ± std shown under the tabs. Only the visible chart is rebuilt, at most
// every kRefreshMs; the time spent is counted.
// The time charts share one time cursor with the map: they draw up to the step the map
// shows, with a vertical line there; a click on a time chart asks to seek there
// (seekRequested). Long series are drawn as their per-pixel-column envelope; the Error
// tab's y axes are chosen in its "Error axis" box: logarithmic (the default), linear, or
// one linear axis per magnitude group (scene's ErrorAxes::PerSeries).
// With two recorded runs chosen in the Runs panel (setRunComparison), the Error tab
// shows their error series, A and B, instead of the live run's.
#include <memory>
#include <vector>

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include "eval/relations.h"
#include "runs/run_record.h"
#include "slam/run_history.h"
#include "slam/snapshot.h"
#include "workbench/run_frame.h"

class QComboBox;
class QLabel;
class QTabWidget;

namespace pfslam {

class ChartFigure;
class VtkViewWidget;

enum class PlotKind { Neff = 0, Weights = 1, Timing = 2, Error = 3 };

class PlotsPanel : public QWidget {
  Q_OBJECT
 public:
  static constexpr int kRefreshMs = 100;

  explicit PlotsPanel(QWidget* parent = nullptr);
  ~PlotsPanel() override;

  // The histories grew (or were reset); the panel keeps the pointers.
  void setHistories(const RunHistory* pf, const RunHistory* dr);
  void historiesChanged();
  // The snapshot whose weights the histogram shows.
  void setSnapshot(SnapshotPtr snapshot);
  // The frame shown: its primary snapshot's weights, both engines' trajectories for
  // the relations error.
  void setFrame(const RunFramePtr& frame);
  // The relations of the dataset (null: none; the Error tab then plots the ground-truth
  // error) and the file they came from.
  void setRelations(std::shared_ptr<const std::vector<Relation>> relations, const QString& file);
  QLabel* relationsLabel() const { return relationsLabel_; }
  // Milliseconds spent rebuilding charts since the panel was created.
  double rebuildMs() const { return rebuildMs_; }

  ChartFigure& figure(PlotKind kind) { return *figures_[static_cast<int>(kind)]; }
  VtkViewWidget* viewWidget(PlotKind kind) const { return views_[static_cast<int>(kind)]; }
  QTabWidget* tabs() const { return tabs_; }
  // The Error tab's axes: items in ErrorAxes order (Linear, Log, Per series).
  QComboBox* errorAxesBox() const { return errorAxes_; }
  // Recorded runs A and B (either may be null); both null = the live run again.
  void setRunComparison(RunRecordPtr a, RunRecordPtr b);
  PlotKind currentKind() const;
  // Rebuilds `kind`'s chart now from the current data.
  void rebuild(PlotKind kind);

 signals:
  // The user clicked a time chart at this time (the dataset's clock, seconds).
  void seekRequested(double t);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void scheduleRefresh();
  void refreshVisible();
  void refreshRelations();

  QTabWidget* tabs_;
  std::vector<std::unique_ptr<ChartFigure>> figures_;
  std::vector<VtkViewWidget*> views_;
  const RunHistory* pf_ = nullptr;
  const RunHistory* dr_ = nullptr;
  SnapshotPtr snapshot_;
  RunFramePtr frame_;
  std::shared_ptr<const std::vector<Relation>> relations_;
  QString relationsFile_;
  QLabel* relationsLabel_;
  QComboBox* errorAxes_;
  RunRecordPtr runA_, runB_;
  QTimer refresh_;
  double rebuildMs_ = 0.0;
};

}  // namespace pfslam
