// MainWindow's Runs dock (panels/runs_panel.h): every run that reaches its end is saved
// to the project folder with a map thumbnail and listed; runs chosen as A and B are
// overlaid on the map and in the Error plot; a run's parameters (and engines, where the
// open dataset allows them) are applied to the form and the run restarts with them.
// The project folder is the last one opened (File ▸ Open project…), else
// $PFSLAM_PROJECT_DIR, else "project" in the user's data location.
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>

#include "common/error.h"
#include "panels/parameters_panel.h"
#include "panels/runs_panel.h"
#include "plots/plots_panel.h"
#include "scene/engine_labels.h"
#include "slam/engine_factory.h"
#include "slam/slam_options.h"
#include "workbench/main_window.h"
#include "workbench/map_view.h"
#include "workbench/run_thumbnail.h"
#include "workbench/session_controller.h"

namespace pfslam {

namespace {

std::vector<RunOverlay> overlaysOf(const RunRecordPtr& a, const RunRecordPtr& b) {
  std::vector<RunOverlay> overlays;
  for (const auto& [run, tag] : {std::pair{a, "A"}, std::pair{b, "B"}}) {
    if (!run) continue;
    for (std::size_t i = 0; i < run->engines.size(); ++i)
      overlays.push_back({std::string(tag) + ": " + engineLabel(run->engines[i].engine) +
                              ", seed " + std::to_string(run->seed),
                          runOverlayColour(tag[0] == 'B', i), run->engines[i].trajectory});
  }
  return overlays;
}

}  // namespace

QString MainWindow::defaultProjectDir() {
  // PFSLAM_PROJECT_DIR overrides (the test suites point it into the build folder).
  const QString fromEnvironment = qEnvironmentVariable("PFSLAM_PROJECT_DIR");
  if (!fromEnvironment.isEmpty()) return fromEnvironment;
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/project";
}

void MainWindow::buildRunsDock(QDockWidget* besides) {
  runsPanel_ = new RunsPanel(this);
  auto* dock = new QDockWidget(tr("Runs"), this);
  dock->setObjectName("runsDock");
  dock->setWidget(runsPanel_);
  addDockWidget(Qt::LeftDockWidgetArea, dock);
  tabifyDockWidget(besides, dock);
  connect(runsPanel_, &RunsPanel::openProjectRequested, this, &MainWindow::chooseProject);
  connect(runsPanel_, &RunsPanel::problem, this,
          [this](const QString& message) { showError(tr("Runs"), message); });
  connect(runsPanel_, &RunsPanel::comparisonChanged, this,
          [this](const RunRecordPtr& a, const RunRecordPtr& b) {
            mapView_->setRunOverlays(overlaysOf(a, b));
            plotsPanel_->setRunComparison(a, b);
          });
  connect(runsPanel_, &RunsPanel::applyRequested, this, &MainWindow::applyRun);
  connect(session_, &SessionController::runRecorded, this, &MainWindow::onRunRecorded);
}

void MainWindow::openProject(const QString& dir) {
  runsPanel_->openProject(dir);
  QSettings().setValue("runs/project", runsPanel_->projectDir());
}

void MainWindow::chooseProject() {
  const QString dir =
      QFileDialog::getExistingDirectory(this, tr("Open project folder"), runsPanel_->projectDir());
  if (!dir.isEmpty()) openProject(dir);
}

void MainWindow::onRunRecorded(const FinishedRunPtr& run) {
  if (!run || !run->record) return;
  const DatasetPtr dataset = session_->dataset();
  std::shared_ptr<const GroundTruth> truth;
  if (dataset && dataset->groundTruth)
    truth = std::shared_ptr<const GroundTruth>(dataset, &*dataset->groundTruth);
  // Said by the "Run complete" message that follows (runFinished).
  if (runsPanel_->addRun(*run->record, renderRunThumbnail(*run, truth)))
    savedNote_ = tr(" — saved as run #%1 in %2")
                     .arg(runsPanel_->runs().size())
                     .arg(QDir::toNativeSeparators(runsPanel_->projectDir()));
}

void MainWindow::applyRun(const RunRecordPtr& run) {
  if (!run) return;
  SlamOptions options;
  try {
    options = parseSlamOptions(run->parameters);
  } catch (const Error& e) {
    showError(tr("Cannot apply the run's parameters"), QString::fromUtf8(e.what()));
    return;
  }
  parametersPanel_->setOptions(options, QString::fromStdString("run " + run->id));
  // The run's engines too, where the open dataset can run them.
  const DatasetPtr dataset = session_->dataset();
  const std::string primary = run->engines.front().engine;
  const std::string compared = run->engines.size() > 1 ? run->engines[1].engine : std::string();
  const bool runnable = dataset && engineUnavailableReason(primary, *dataset).empty() &&
                        (compared.empty() || engineUnavailableReason(compared, *dataset).empty());
  if (runnable)
    setEngines(QString::fromStdString(primary), QString::fromStdString(compared));
  else
    applySettings();
  statusBar()->showMessage(
      tr("Parameters of run %1 (%2) applied")
          .arg(QString::fromStdString(run->id), QString::fromStdString(run->label())),
      10000);
}

}  // namespace pfslam
