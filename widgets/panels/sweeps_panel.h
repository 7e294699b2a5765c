#pragma once
// SweepsPanel: opens a sweep folder (`pfslam sweep --out DIR`), shows its summary over
// seeds (one row per setting: varied options, runs ok/failed, mean/std/worst of the
// errors, N_eff, wall time) in a sortable table with a text filter, the sweep figures
// (error vs each varied option with the seed spread, heat map, Pareto; drawn by the
// sweep library into a temporary folder, the sweep folder is not written), and loads a
// row's options as the current parameters or opens one of its runs for replay.
#include <QString>
#include <QTemporaryDir>
#include <QWidget>

#include <memory>
#include <vector>

#include "sweep/sweep_results.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSortFilterProxyModel;
class QStandardItemModel;
class QTableView;

namespace pfslam {

class SweepsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SweepsPanel(QWidget* parent = nullptr);

  // Reads DIR's plan and reports and fills the table and figures; throws pfslam::Error
  // (ConfigError naming the file) when DIR is not a sweep folder.
  void openSweep(const QString& dir);
  // The summary row shown at table row `row` (after sorting/filtering).
  const sweep::SummaryRow* summaryAt(int row) const;

  QTableView* table() const { return table_; }
  QLineEdit* filterField() const { return filter_; }
  QComboBox* figureChooser() const { return figures_; }
  QLabel* figureView() const { return figure_; }
  const QString& sweepDir() const { return dir_; }

  // Writes the selected row's options as a preset into the panel's temporary folder and
  // emits parametersRequested(file); false when no row is selected.
  bool useSelectedAsParameters();
  // Emits replayRequested for the selected row's first finished run; false when none.
  bool replaySelected();

 signals:
  // A preset file (complete options) to load as the current parameters.
  void parametersRequested(const QString& presetFile);
  // Open `dataset` with the run's options (`presetFile`, its report's parameters) and
  // `engine` as the primary engine.
  void replayRequested(const QString& dataset, const QString& presetFile, const QString& engine);
  // Opening a folder failed (message names the file and the problem).
  void sweepError(const QString& message);

 private:
  void chooseFolder();
  void fillTable();
  void showFigure(int index);
  int selectedSummary() const;

  QString dir_;
  std::vector<std::string> variedKeys_;
  std::vector<sweep::ResultRow> rows_;
  std::vector<sweep::SummaryRow> summary_;
  std::unique_ptr<QTemporaryDir> scratch_;
  QLabel* title_;
  QLineEdit* filter_;
  QStandardItemModel* model_;
  QSortFilterProxyModel* proxy_;
  QTableView* table_;
  QComboBox* figures_;
  QLabel* figure_;
  QPushButton* useButton_;
  QPushButton* replayButton_;
};

}  // namespace pfslam
