// MainWindow's Sweeps dock (panels/sweeps_panel.h), opened from File ▸ Open sweep…
// (Ctrl+Shift+W) and shown or hidden from View ▸ Sweeps: a row's options become the
// current parameters; a replay opens the run's dataset, then applies its options and
// engine once the dataset is open (the opening itself resets the form to the dataset's
// preset).
#include <QDockWidget>
#include <QFileDialog>
#include <QStatusBar>

#include "common/error.h"
#include "panels/parameters_panel.h"
#include "panels/sweeps_panel.h"
#include "workbench/main_window.h"

namespace pfslam {

void MainWindow::buildSweepsDock(QDockWidget* besides) {
  sweepsPanel_ = new SweepsPanel(this);
  auto* dock = new QDockWidget(tr("Sweeps"), this);
  dock->setObjectName("sweepsDock");
  dock->setWidget(sweepsPanel_);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  tabifyDockWidget(besides, dock);
  besides->raise();
  connect(sweepsPanel_, &SweepsPanel::parametersRequested, this, [this](const QString& file) {
    try {
      parametersPanel_->loadPreset(file);
      statusBar()->showMessage(tr("Parameters set from the sweep row"), 8000);
    } catch (const Error& e) {
      showError(tr("Cannot use the sweep row"), QString::fromUtf8(e.what()));
    }
  });
  connect(sweepsPanel_, &SweepsPanel::replayRequested, this,
          [this](const QString& dataset, const QString& preset, const QString& engine) {
            pendingReplayPreset_ = preset;
            pendingReplayEngine_ = engine;
            openPath(dataset);
          });
  connect(sweepsPanel_, &SweepsPanel::sweepError, this,
          [this](const QString& message) { showError(tr("Sweeps"), message); });
}

void MainWindow::showSweepsDock() {
  auto* dock = findChild<QDockWidget*>("sweepsDock");
  dock->show();
  dock->raise();
}

void MainWindow::openSweep(const QString& dir) {
  try {
    sweepsPanel_->openSweep(dir);
  } catch (const std::exception& e) {
    showError(tr("Cannot open the sweep"), QString::fromUtf8(e.what()));
    return;
  }
  showSweepsDock();
  statusBar()->showMessage(tr("Sweep %1 opened").arg(dir), 8000);
}

void MainWindow::chooseSweep() {
  const QString dir =
      QFileDialog::getExistingDirectory(this, tr("Open sweep folder"), sweepsPanel_->sweepDir());
  if (!dir.isEmpty()) openSweep(dir);
}

void MainWindow::applyPendingReplay() {
  if (pendingReplayPreset_.isEmpty()) return;
  const QString preset = pendingReplayPreset_, engine = pendingReplayEngine_;
  pendingReplayPreset_.clear();
  pendingReplayEngine_.clear();
  try {
    parametersPanel_->loadPreset(preset);
    setEngines(engine, {});
    statusBar()->showMessage(tr("Replaying the sweep run (%1) — press Space to run").arg(engine),
                             15000);
  } catch (const Error& e) {
    showError(tr("Cannot replay the sweep run"), QString::fromUtf8(e.what()));
  }
}

}  // namespace pfslam
