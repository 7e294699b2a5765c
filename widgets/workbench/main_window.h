#pragma once
// MainWindow: the workbench — the map views in the centre; docks for the dataset, the
// parameters, the display options, playback and the plots; menus and shortcuts;
// status-bar messages. Opening (dialog, drag and drop, recent list, demo) goes through
// the worker; a loader error is shown in a message box and the previous dataset and
// run stay. Geometry and dock state are saved in QSettings; closing stops the worker
// thread (SessionController::shutdown) before the window goes.
#include <QMainWindow>
#include <QMessageBox>
#include <QString>
#include <QTimer>

#include <functional>

#include "workbench/figure_exporter.h"
#include "workbench/finished_run.h"
#include "workbench/run_frame.h"
#include "workbench/run_settings.h"
#include "workbench/workbench_actions.h"

class QDockWidget;
class QLabel;

namespace pfslam {

class DatasetPanel;
class DisplayPanel;
class MapView;
class ParametersPanel;
class PlaybackPanel;
class PlotsPanel;
class RunsPanel;
class SweepsPanel;
class SessionController;

struct StartupOptions {
  QString path = "demo";    // dataset to open at start ("demo" = the built-in world)
  bool autoRun = false;     // start running once opened
  bool sideBySide = false;  // start in the side-by-side comparison layout
};

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  static constexpr int kCompactWidth = 1300;  // logical pixels
  // Wide layout: the left column's share of the window's width (between the two
  // limits, logical pixels) and the plots column's share.
  static constexpr double kLeftShare = 0.17, kPlotsShare = 0.28;
  static constexpr int kLeftMinWidth = 300, kLeftMaxWidth = 520;
  // A resize by more than this fraction of the width or height re-proportions the docks
  // (a maximised window, another screen); smaller ones keep what the user dragged.
  static constexpr double kLargeResize = 0.25;

  explicit MainWindow(const StartupOptions& startup = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  void openPath(const QString& path, bool autoRun = false);
  // Opens a sweep folder in the Sweeps dock and shows the dock (File ▸ Open sweep… asks
  // for the folder); a folder that is not a sweep gets a message, the dock keeps its sweep.
  void openSweep(const QString& dir);
  // The engines compared (slam's engineNames(); comparison empty = none); restarts the run.
  void setEngines(const QString& primary, const QString& comparison);
  // Lists the runs of a project folder in the Runs dock (created when absent); new runs
  // are saved there. Remembered for the next start.
  void openProject(const QString& dir);
  // $PFSLAM_PROJECT_DIR, else "project" in the user's data location: the project until
  // another is opened.
  static QString defaultProjectDir();

  // Exports (throw pfslam::Error naming the file on failure); the File menu's slots
  // ask for the target and call these.
  void writeFigure(const FigureRequest& request);
  // Writes <pgm> and the YAML beside it (same base name).
  void writeMapFiles(const QString& pgm);
  // The texture map of the shown frame as PNG (map.pgm orientation); throws when none.
  void writeTextureFile(const QString& png);
  // Writes trajectory_<engine>.tum for both engines shown (trajectory_pf.tum and
  // trajectory_dr.tum by default, as `pfslam run` names them) and, with ground truth,
  // truth.tum into `folder`.
  void writeTrajectories(const QString& folder);
  // Asks the worker for slam's run report (asynchronous: SessionController::reportWritten).
  void writeReport(const QString& file);

  SessionController& session() { return *session_; }
  MapView* mapView() const { return mapView_; }
  DatasetPanel* datasetPanel() const { return datasetPanel_; }
  ParametersPanel* parametersPanel() const { return parametersPanel_; }
  DisplayPanel* displayPanel() const { return displayPanel_; }
  PlaybackPanel* playbackPanel() const { return playbackPanel_; }
  PlotsPanel* plotsPanel() const { return plotsPanel_; }
  SweepsPanel* sweepsPanel() const { return sweepsPanel_; }
  RunsPanel* runsPanel() const { return runsPanel_; }
  const WorkbenchActions& actions() const { return actions_; }
  const RunSettings& settings() const { return settings_; }
  QLabel* fpsLabel() const { return fpsLabel_; }
  QLabel* cursorLabel() const { return cursorLabel_; }

 protected:
  void closeEvent(QCloseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildDocks();
  void buildSweepsDock(QDockWidget* besides);  // main_window_sweeps.cpp
  void applyPendingReplay();                   // main_window_sweeps.cpp
  void buildRunsDock(QDockWidget* besides);    // main_window_runs.cpp
  void chooseProject();
  void onRunRecorded(const FinishedRunPtr& run);
  void applyRun(const RunRecordPtr& run);
  // Playback and plots: a column right of the map on wide windows, a row under it
  // below kCompactWidth (1024 × 700 keeps the map and every plot tab visible).
  // main_window_layout.cpp.
  void reflowDocks();
  // Dock sizes as shares of the window: on first show (unless a saved layout was
  // restored), when reflowDocks() moved the docks and after a large resize. Wide: the
  // left column kLeftShare, the plots column kPlotsShare, the map the rest; Playback
  // only as tall as its controls, the plots the rest of the column. Compact: playback
  // and plots share the row under the map 1 : 2, the row 2/5 of the height.
  void proportionDocks();
  void buildMenus();
  void connectPanels();
  void connectSession();
  void restoreWindowState();
  void onDatasetOpened(const QString& path, const QString& summary);
  void onOpenFailed(const QString& path, const QString& message);
  void onFrame();
  void onScrub(int index, bool live);
  // Shows the recorded frame at or before dataset time t (s): the plots' time cursor.
  void seekTo(double t);
  void onParametersChanged(bool restartNeeded);
  // Asks before a run beyond the memory limit or ~10 min (run_cost_guard.h); false =
  // declined and the form reverted. showRunCost() refreshes the panel's estimate.
  bool acceptRunCost();
  void showRunCost();
  void applySettings();
  void showThresholds();  // the shown engine's occupancy thresholds → the map view
  void showError(const QString& title, const QString& message);
  void showMessage(QMessageBox::Icon icon, const QString& title, const QString& message,
                   const QString& name);
  // Where the open dialogs start: the folder of the last dataset opened.
  QString lastDataFolder() const;
  void chooseFolder();
  void chooseFile();
  void chooseSweep();
  void showSweepsDock();
  void exportFigure();
  void exportMap();
  void exportTrajectories();
  void exportTexture();
  void exportReport();
  void updateFps();
  RunFramePtr shownFrame() const;
  void guarded(const std::function<void()>& write, const QString& target);

  SessionController* session_;
  WorkbenchActions actions_;
  MapView* mapView_;
  DatasetPanel* datasetPanel_ = nullptr;
  ParametersPanel* parametersPanel_ = nullptr;
  DisplayPanel* displayPanel_ = nullptr;
  PlaybackPanel* playbackPanel_ = nullptr;
  PlotsPanel* plotsPanel_ = nullptr;
  SweepsPanel* sweepsPanel_ = nullptr;
  RunsPanel* runsPanel_ = nullptr;
  QString savedNote_;  // where the run that just finished was saved (status bar)
  QString pendingReplayPreset_, pendingReplayEngine_;  // a sweep run to replay once opened
  QLabel* fpsLabel_ = nullptr;
  QLabel* cursorLabel_ = nullptr;
  QTimer fpsTimer_;
  RunSettings settings_;
  QString datasetPath_;
  long long lastPaintCount_ = 0;
  bool restoredDocks_ = false;  // restoreState() applied a saved dock layout
  bool shown_ = false;          // showEvent() has laid out the docks once
  QSize proportionedFor_;       // the window size proportionDocks() last laid out
};

}  // namespace pfslam
