#include "workbench/main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>

#include "common/version.h"
#include "panels/dataset_panel.h"
#include "panels/display_panel.h"
#include "panels/parameters_panel.h"
#include "panels/playback_panel.h"
#include "plots/plots_panel.h"
#include "slam/engine_factory.h"
#include "slam/slam_options.h"
#include "workbench/map_tools.h"
#include "workbench/map_view.h"
#include "workbench/opened_dataset.h"
#include "workbench/recent_datasets.h"
#include "workbench/run_cost_guard.h"
#include "workbench/session_controller.h"
#include "workbench/shortcut_guard.h"
#include "workbench/snapshot_history.h"

namespace pfslam {

namespace {

// Panels taller than a small screen scroll inside their dock instead of making the
// window taller than the screen (1024 × 700).
QWidget* scrolling(QWidget* content) {
  auto* scroll = new QScrollArea;
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  return scroll;
}

QDockWidget* makeDock(QMainWindow* window, const QString& title, const QString& name,
                      QWidget* content, Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, window);
  dock->setObjectName(name);  // saveState() keys docks by object name
  dock->setWidget(content);
  window->addDockWidget(area, dock);
  return dock;
}

}  // namespace

MainWindow::MainWindow(const StartupOptions& startup, QWidget* parent)
    : QMainWindow(parent),
      session_(new SessionController(this)),
      actions_(WorkbenchActions::create(this)),
      mapView_(new MapView(this)) {
  setObjectName("MainWindow");
  setWindowTitle(tr("PF-SLAM Workbench"));
  setWindowIcon(QIcon(":/icons/pfslam.svg"));
  setAcceptDrops(true);
  // Space, S, R, F act on the run and the view even while a number field has the focus.
  qApp->installEventFilter(new ShortcutGuard(this));
  setCentralWidget(mapView_);
  buildDocks();
  buildMenus();
  connectPanels();
  connectSession();
  cursorLabel_ = new QLabel(tr("x — m, y — m"), this);
  cursorLabel_->setObjectName("cursorReadout");
  cursorLabel_->setToolTip(tr("World position under the pointer (map frame, metres)"));
  statusBar()->addPermanentWidget(cursorLabel_);
  fpsLabel_ = new QLabel(tr("View — fps"), this);
  fpsLabel_->setToolTip(tr("Repaints per second of the map view"));
  statusBar()->addPermanentWidget(fpsLabel_);
  fpsTimer_.setInterval(1000);
  connect(&fpsTimer_, &QTimer::timeout, this, &MainWindow::updateFps);
  fpsTimer_.start();
  // 1600 × 1000 where the screen has room, else the screen's available area (1024 × 700:
  // the docks re-flow under the map, reflowDocks()).
  const QSize room = screen() ? screen()->availableGeometry().size() : QSize(1600, 1000);
  resize(std::min(1600, room.width()), std::min(1000, room.height()));
  restoreWindowState();
  datasetPanel_->setRecent(RecentDatasets::load());
  openProject(QSettings().value("runs/project", defaultProjectDir()).toString());
  applySettings();
  if (startup.sideBySide) actions_.sideBySide->setChecked(true);
  if (!startup.path.isEmpty()) openPath(startup.path, startup.autoRun);
}

MainWindow::~MainWindow() {
  session_->shutdown();
}

void MainWindow::buildDocks() {
  datasetPanel_ = new DatasetPanel(this);
  parametersPanel_ = new ParametersPanel(this);
  displayPanel_ = new DisplayPanel(this);
  playbackPanel_ = new PlaybackPanel({actions_.runPause, actions_.step, actions_.restart}, this);
  plotsPanel_ = new PlotsPanel(this);
  plotsPanel_->setHistories(&session_->primaryHistory(), &session_->comparedHistory());
  // The left and right columns reach down to the status bar; the row under the map
  // (compact layout) is only as wide as the map.
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  auto* dataset = makeDock(this, tr("Dataset"), "datasetDock", scrolling(datasetPanel_),
                           Qt::LeftDockWidgetArea);
  auto* params =
      makeDock(this, tr("Parameters"), "parametersDock", parametersPanel_, Qt::LeftDockWidgetArea);
  auto* display = makeDock(this, tr("Display"), "displayDock", scrolling(displayPanel_),
                           Qt::LeftDockWidgetArea);
  tabifyDockWidget(dataset, params);
  tabifyDockWidget(params, display);
  dataset->raise();
  makeDock(this, tr("Playback"), "playbackDock", playbackPanel_, Qt::RightDockWidgetArea);
  auto* plots = makeDock(this, tr("Plots"), "plotsDock", plotsPanel_, Qt::RightDockWidgetArea);
  buildSweepsDock(plots);
  buildRunsDock(display);
  dataset->raise();
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addActions({actions_.openFile, actions_.openFolder, actions_.openDemo, actions_.openSweep,
                    actions_.openProject});
  file->addSeparator();
  file->addActions({actions_.exportFigure, actions_.exportMap, actions_.exportTrajectories,
                    actions_.exportTexture, actions_.exportReport});
  file->addSeparator();
  file->addAction(actions_.quit);
  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->addActions({actions_.runPause, actions_.step, actions_.restart});
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addActions({actions_.fit, actions_.follow, actions_.measure, actions_.sideBySide});
  view->addSeparator();
  for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(actions_.about);

  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName("mainToolBar");
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->addActions({actions_.openFile, actions_.openDemo});
  bar->addSeparator();
  bar->addActions({actions_.runPause, actions_.step, actions_.restart});
  bar->addSeparator();
  bar->addActions({actions_.fit, actions_.follow, actions_.measure, actions_.sideBySide,
                   actions_.exportFigure});

  connect(actions_.openFolder, &QAction::triggered, this, &MainWindow::chooseFolder);
  connect(actions_.openFile, &QAction::triggered, this, &MainWindow::chooseFile);
  connect(actions_.openDemo, &QAction::triggered, this, [this] { openPath("demo"); });
  connect(actions_.openSweep, &QAction::triggered, this, &MainWindow::chooseSweep);
  connect(actions_.openProject, &QAction::triggered, this, &MainWindow::chooseProject);
  connect(actions_.quit, &QAction::triggered, this, &QWidget::close);
  connect(actions_.runPause, &QAction::triggered, session_, &SessionController::togglePause);
  connect(actions_.step, &QAction::triggered, session_, &SessionController::stepOnce);
  connect(actions_.restart, &QAction::triggered, session_, &SessionController::restart);
  connect(actions_.fit, &QAction::triggered, mapView_, &MapView::fitView);
  connect(actions_.follow, &QAction::toggled, mapView_, &MapView::setFollow);
  connect(actions_.measure, &QAction::toggled, mapView_->tools(), &MapTools::setMeasuring);
  connect(mapView_->tools(), &MapTools::cursorMoved, this, [this](double x, double y, bool in) {
    cursorLabel_->setText(in ? tr("x %1 m, y %2 m").arg(x, 0, 'f', 2).arg(y, 0, 'f', 2)
                             : tr("x — m, y — m"));
  });
  connect(mapView_->tools(), &MapTools::measured, this, [this](const Measurement& m) {
    statusBar()->showMessage(tr("Measured %1 m at %2\u00b0 (from %3, %4 to %5, %6 m)")
                                 .arg(m.length(), 0, 'f', 3)
                                 .arg(m.angleDegrees(), 0, 'f', 1)
                                 .arg(m.from.x(), 0, 'f', 2)
                                 .arg(m.from.y(), 0, 'f', 2)
                                 .arg(m.to.x(), 0, 'f', 2)
                                 .arg(m.to.y(), 0, 'f', 2),
                             15000);
  });
  connect(actions_.sideBySide, &QAction::toggled, this, [this](bool on) {
    mapView_->setLayout(on ? MapLayout::SideBySide : MapLayout::Overlay);
    displayPanel_->showSideBySide(on);
  });
  connect(actions_.exportFigure, &QAction::triggered, this, &MainWindow::exportFigure);
  connect(actions_.exportMap, &QAction::triggered, this, &MainWindow::exportMap);
  connect(actions_.exportTrajectories, &QAction::triggered, this, &MainWindow::exportTrajectories);
  connect(actions_.exportTexture, &QAction::triggered, this, &MainWindow::exportTexture);
  connect(actions_.exportReport, &QAction::triggered, this, &MainWindow::exportReport);
  connect(actions_.about, &QAction::triggered, this, [this] {
    QMessageBox::about(this, tr("About PF-SLAM Workbench"),
                       tr("PF-SLAM Workbench %1\nParticle-filter SLAM for 2D LiDAR: occupancy "
                          "grids, laser-grid correlation, dead reckoning beside the filter.")
                           .arg(QString::fromStdString(versionString())));
  });
}

void MainWindow::connectPanels() {
  connect(datasetPanel_, &DatasetPanel::openFolderRequested, this, &MainWindow::chooseFolder);
  connect(datasetPanel_, &DatasetPanel::openFileRequested, this, &MainWindow::chooseFile);
  connect(datasetPanel_, &DatasetPanel::demoRequested, this, [this] { openPath("demo"); });
  connect(datasetPanel_, &DatasetPanel::recentRequested, this,
          [this](const QString& path) { openPath(path); });
  connect(datasetPanel_, &DatasetPanel::settingsEdited, this, &MainWindow::applySettings);
  connect(parametersPanel_, &ParametersPanel::optionsChanged, this,
          [this](const SlamOptions&, bool restart) { onParametersChanged(restart); });
  connect(parametersPanel_, &ParametersPanel::presetApplied, this, [this] {
    RunSettings shown = settings_;
    shown.slam = parametersPanel_->options();
    datasetPanel_->showSettings(shown);
  });
  connect(parametersPanel_, &ParametersPanel::presetError, this,
          [this](const QString& message) { statusBar()->showMessage(message, 8000); });
  connect(parametersPanel_, &ParametersPanel::editRejected, this,
          [this](const QString& message) { statusBar()->showMessage(message, 8000); });
  connect(displayPanel_, &DisplayPanel::sceneOptionsChanged, mapView_, &MapView::setSceneOptions);
  connect(displayPanel_, &DisplayPanel::sideBySideChanged, actions_.sideBySide,
          &QAction::setChecked);
  connect(displayPanel_, &DisplayPanel::enginesChanged, this,
          [this](const QString& primary, const QString& comparison) {
            setEngines(primary, comparison);
          });
  connect(playbackPanel_, &PlaybackPanel::speedChanged, session_, &SessionController::setSpeed);
  connect(playbackPanel_, &PlaybackPanel::scrubbed, this, &MainWindow::onScrub);
  // One time cursor: a click on a plot shows the recorded step at that time.
  connect(plotsPanel_, &PlotsPanel::seekRequested, this, &MainWindow::seekTo);
}

void MainWindow::connectSession() {
  connect(session_, &SessionController::frameReady, this, &MainWindow::onFrame);
  connect(session_, &SessionController::historyGrew, plotsPanel_, &PlotsPanel::historiesChanged);
  connect(session_, &SessionController::loadStarted, this, [this](const QString& path) {
    statusBar()->showMessage(tr("Loading %1 …").arg(path == "demo" ? tr("the demo world") : path));
  });
  connect(session_, &SessionController::datasetOpened, this,
          [this](DatasetPtr, const QString& path, const QString& summary) {
            onDatasetOpened(path, summary);
          });
  connect(session_, &SessionController::openFailed, this, &MainWindow::onOpenFailed);
  connect(session_, &SessionController::runningChanged, this, [this](bool running) {
    actions_.showRunning(running);
    statusBar()->showMessage(running ? tr("Running") : tr("Paused"), 3000);
  });
  connect(session_, &SessionController::runFinished, this, [this] {
    statusBar()->showMessage(tr("Run complete") + savedNote_, 10000);
    savedNote_.clear();
  });
  connect(session_, &SessionController::reportWritten, this,
          [this](const QString& file, const QString& error) {
            if (error.isEmpty())
              statusBar()->showMessage(tr("Wrote %1").arg(file), 8000);
            else
              showError(tr("Export failed"), error);
          });
  connect(session_, &SessionController::runFailed, this,
          [this](const QString& message) { showError(tr("The run stopped"), message); });
}

void MainWindow::restoreWindowState() {
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoredDocks_ = restoreState(settings.value("window/state").toByteArray());
}

void MainWindow::openPath(const QString& path, bool autoRun) {
  session_->openDataset(path, autoRun);
}

void MainWindow::chooseFolder() {
  const QString folder =
      QFileDialog::getExistingDirectory(this, tr("Open dataset folder"), lastDataFolder());
  if (!folder.isEmpty()) openPath(folder);
}

void MainWindow::chooseFile() {
  const QString file = QFileDialog::getOpenFileName(
      this, tr("Open dataset file"), lastDataFolder(),
      tr("Datasets (*.clf *.log *.gz *.bz2 *.mat *.npz);;All files (*)"));
  if (!file.isEmpty()) openPath(file);
}

QString MainWindow::lastDataFolder() const {
  // The folder of the last dataset opened (a folder dataset: its parent), else home.
  const QString last = QSettings().value("dialogs/lastDataFolder").toString();
  return last.isEmpty() || !QFileInfo(last).isDir() ? QDir::homePath() : last;
}

void MainWindow::setEngines(const QString& primary, const QString& comparison) {
  settings_.primaryEngine = primary.toStdString();
  settings_.comparisonEngine = comparison.toStdString();
  displayPanel_->showEngines(primary, QString::fromStdString(settings_.comparison()));
  applySettings();  // restarts the run with the engines chosen
}

void MainWindow::onDatasetOpened(const QString& path, const QString& summary) {
  datasetPath_ = path;
  if (path != "demo") {
    const QFileInfo opened(path);
    QSettings().setValue("dialogs/lastDataFolder", opened.absolutePath());
  }
  const OpenedDataset& opened = session_->opened();
  const DatasetPtr dataset = session_->dataset();
  datasetPanel_->setSummary(path == "demo" ? tr("Built-in demo world") : path, summary);
  datasetPanel_->setRecent(RecentDatasets::add(path));
  mapView_->clear();
  if (dataset->groundTruth)
    mapView_->setGroundTruth(std::shared_ptr<const GroundTruth>(dataset, &*dataset->groundTruth));
  playbackPanel_->resetTimeline();
  setWindowTitle(tr("%1 — PF-SLAM Workbench").arg(QString::fromStdString(dataset->name)));
  // A first-time user sees the start of the run: say how to start it.
  statusBar()->showMessage(tr("Opened %1: %2 scans, %3 s — press Space (Run) to start, S to "
                              "step one scan")
                               .arg(QString::fromStdString(dataset->name))
                               .arg(dataset->scans.size())
                               .arg(dataset->endTime() - dataset->startTime(), 0, 'f', 1),
                           15000);
  // The worker built the run once with the dataset family's preset (demo.json,
  // carmen.json, …) and the full time range: the forms show those settings without
  // asking for another restart.
  parametersPanel_->setDefaultPreset(QString::fromStdString(presetForFormat(dataset->format)));
  // The user's edits against the previous preset stay on top of the new one (and the
  // run restarts with them); without edits the run the worker built is the one shown.
  const QStringList kept =
      parametersPanel_->setPresetKeepingEdits(opened.settings.slam, opened.preset);
  settings_ = opened.settings;
  playbackPanel_->setScanCount(settings_.scansInRange(*dataset));
  showRunCost();
  datasetPanel_->showSettings(settings_);
  displayPanel_->showEngines(QString::fromStdString(settings_.primaryEngine),
                             QString::fromStdString(settings_.comparison()));
  std::vector<std::pair<QString, QString>> unavailable;
  for (const std::string& name : engineNames()) {
    if (const std::string reason = engineUnavailableReason(name, *dataset); !reason.empty())
      unavailable.emplace_back(QString::fromStdString(name), QString::fromStdString(reason));
    else if (name != "dr" && !opened.laserProblem.isEmpty())
      unavailable.emplace_back(QString::fromStdString(name), opened.laserProblem);
  }
  displayPanel_->setUnavailableEngines(unavailable);
  // The laser check of `pfslam run`: said at once, not only in the status bar.
  if (!opened.laserProblem.isEmpty())
    showMessage(QMessageBox::Warning, tr("Laser not usable"),
                tr("%1\n\nThe particle filters are off for this dataset; dead reckoning runs "
                   "alone.")
                    .arg(opened.laserProblem),
                "laserBox");
  showThresholds();
  plotsPanel_->setRelations(opened.relations, opened.relationsFile);
  if (!opened.warning.isEmpty()) statusBar()->showMessage(opened.warning, 10000);
  if (!kept.isEmpty()) {
    applySettings();
    statusBar()->showMessage(
        tr("Kept your edited parameters (%1) on top of %2").arg(kept.join(", "), opened.preset),
        10000);
  }
  applyPendingReplay();
}

void MainWindow::onOpenFailed(const QString& path, const QString& message) {
  statusBar()->showMessage(tr("Could not open %1").arg(path), 8000);
  showError(tr("Cannot open dataset"), message);
}

void MainWindow::showError(const QString& title, const QString& message) {
  showMessage(QMessageBox::Critical, title, message, "errorBox");
}

void MainWindow::showMessage(QMessageBox::Icon icon, const QString& title, const QString& message,
                             const QString& name) {
  // Window-modal but not blocking: the event loop (and the worker's frames) go on.
  auto* box = new QMessageBox(icon, title, message, QMessageBox::Ok, this);
  box->setObjectName(name);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::onFrame() {
  const RunFramePtr frame = session_->latestFrame();
  if (!frame) return;
  playbackPanel_->setRecordedCount(static_cast<int>(session_->history().size()));
  if (!playbackPanel_->followsLive()) return;  // the user is looking at a recorded step
  mapView_->setFrame(frame, session_->running());
  playbackPanel_->showProgress(*frame, session_->etaSeconds());
  plotsPanel_->setFrame(frame);
}

void MainWindow::onScrub(int index, bool live) {
  const RunFramePtr frame =
      live ? session_->latestFrame() : session_->history().at(static_cast<std::size_t>(index));
  if (!frame) return;
  mapView_->setFrame(frame);
  playbackPanel_->showProgress(*frame, session_->etaSeconds());
  plotsPanel_->setFrame(frame);
}

void MainWindow::seekTo(double t) {
  if (const auto index = session_->history().indexAtOrBeforeTime(t))
    playbackPanel_->showRecorded(static_cast<int>(*index));
}

void MainWindow::onParametersChanged(bool restartNeeded) {
  if (restartNeeded) {
    if (!acceptRunCost()) return;
    applySettings();
    return;
  }
  // Display-only: the thresholds of the thresholded view and the exported map.
  const MappingOptions& m = parametersPanel_->options().mapping;
  settings_.slam.mapping.occupiedThreshold = m.occupiedThreshold;
  settings_.slam.mapping.freeThreshold = m.freeThreshold;
  showThresholds();
}

// The thresholds of the engine shown (rbpf: rbpf.mapping.*; dr, pf: mapping.*), the
// same its own map image uses.
void MainWindow::showThresholds() {
  const MappingOptions& m = engineMapping(settings_.slam, settings_.primaryEngine);
  mapView_->setThresholds(m.occupiedThreshold, m.freeThreshold);
}

bool MainWindow::acceptRunCost() {
  const DatasetPtr dataset = session_->dataset();
  if (!dataset) return true;
  RunSettings next = settings_;
  next.slam = parametersPanel_->options();
  const RunCost cost =
      runCostOf(next, *dataset, settings_, session_->latestFrame(), session_->etaSeconds());
  if (cost.isHeavy() && !confirmRunCost(this, cost)) {
    parametersPanel_->setOptions(settings_.slam, parametersPanel_->presetName());  // revert
    showRunCost();
    return false;
  }
  parametersPanel_->setCostText(costText(cost), cost.isHeavy());
  return true;
}

void MainWindow::showRunCost() {
  const DatasetPtr dataset = session_->dataset();
  if (!dataset) return;
  const RunCost cost =
      runCostOf(settings_, *dataset, settings_, session_->latestFrame(), session_->etaSeconds());
  parametersPanel_->setCostText(costText(cost), cost.isHeavy());
}

void MainWindow::applySettings() {
  settings_.slam = parametersPanel_->options();
  datasetPanel_->applyTo(settings_);
  showThresholds();
  // "Scan k of N": N counts the scans of the time range run, not of the whole dataset.
  if (const DatasetPtr dataset = session_->dataset())
    playbackPanel_->setScanCount(settings_.scansInRange(*dataset));
  session_->setSettings(settings_);
}

void MainWindow::updateFps() {
  const long long count = mapView_->paintCount();
  fpsLabel_->setText(tr("View %1 fps").arg(count - lastPaintCount_));
  lastPaintCount_ = count;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  session_->shutdown();  // stop token, QThread::quit + wait: no thread outlives the window
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const QMimeData* mime = event->mimeData();
  if (mime->hasUrls() && !mime->urls().isEmpty() && mime->urls().first().isLocalFile())
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile()) return;
  openPath(urls.first().toLocalFile());
  event->acceptProposedAction();
}

}  // namespace pfslam
