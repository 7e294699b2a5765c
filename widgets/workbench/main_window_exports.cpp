// MainWindow's exports (File menu): figures, the map, trajectories, the report. The
// write* functions do the work and throw on failure (tests call them); the slots ask
// for the file and show errors in a message box.
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QStatusBar>

#include "common/error.h"
#include "export/map_writer.h"
#include "export/tum_writer.h"
#include "panels/parameters_panel.h"
#include "scene/engine_labels.h"
#include "texture/texture_export.h"
#include "workbench/export_dialog.h"
#include "workbench/figure_exporter.h"
#include "workbench/main_window.h"
#include "workbench/map_view.h"
#include "workbench/session_controller.h"

namespace pfslam {

RunFramePtr MainWindow::shownFrame() const {
  return mapView_->frame() ? mapView_->frame() : session_->latestFrame();
}

void MainWindow::writeFigure(const FigureRequest& request) {
  if (request.source == FigureSource::MapView) {
    // Titled by the dataset and the engines shown ("intel: Rao-Blackwellized PF and Dead
    // reckoning").
    std::string title;
    const DatasetPtr dataset = session_->dataset();
    const RunFramePtr frame = shownFrame();
    if (dataset) {
      title = dataset->name;
      if (frame && frame->primary) title += ": " + engineLabel(frame->primary->engine);
      if (frame && frame->compared) title += " and " + engineLabel(frame->compared->engine);
    }
    exportMapFigure(*mapView_, request, title);
    return;
  }
  const RunFramePtr frame = shownFrame();
  exportChartFigure(request, session_->primaryHistory(), session_->comparedHistory(),
                    frame ? frame->primary : nullptr);
}

void MainWindow::writeMapFiles(const QString& pgm) {
  const RunFramePtr frame = shownFrame();
  if (!frame || !frame->primary || !frame->primary->grid)
    throw Error(pgm.toStdString() + ": there is no map yet (run at least one step)");
  GridImage grid = *frame->primary->grid;  // with the thresholds set in the Parameters panel
  const MappingOptions& m = engineMapping(settings_.slam, settings_.primaryEngine);
  grid.occupiedThreshold = m.occupiedThreshold;
  grid.freeThreshold = m.freeThreshold;
  const QFileInfo info(pgm);
  const QString yaml = info.dir().filePath(info.completeBaseName() + ".yaml");
  writeMap(pgm.toStdString(), yaml.toStdString(), grid);
}

void MainWindow::writeTrajectories(const QString& folder) {
  const RunFramePtr frame = shownFrame();
  if (!frame || !frame->primary)
    throw Error(folder.toStdString() + ": there is no trajectory yet (run at least one step)");
  const QDir dir(folder);
  // trajectory_<engine>.tum, the names `pfslam run` writes (trajectory_pf.tum, …).
  for (const SnapshotPtr& s : {frame->primary, frame->compared})
    if (s)
      writeTumTrajectory(
          dir.filePath("trajectory_" + QString::fromStdString(s->engine) + ".tum").toStdString(),
          s->trajectory);
  const DatasetPtr dataset = session_->dataset();
  if (dataset && dataset->groundTruth)
    writeTumTrajectory(dir.filePath("truth.tum").toStdString(), dataset->groundTruth->poses);
}

void MainWindow::writeTextureFile(const QString& png) {
  const RunFramePtr frame = shownFrame();
  if (!frame || !frame->primary || !frame->primary->texture)
    throw Error(png.toStdString() +
                ": there is no texture map (the dataset has no images, or none was seen yet)");
  writeTexturePng(png.toStdString(), *frame->primary->texture);
}

void MainWindow::writeReport(const QString& file) {
  session_->writeReport(file, parametersPanel_->presetName());
}

void MainWindow::exportFigure() {
  ExportDialog dialog(this);
  if (dialog.exec() != QDialog::Accepted) return;
  const FigureRequest request = dialog.request();
  guarded([&] { writeFigure(request); }, QString::fromStdString(request.target.string()));
}

void MainWindow::exportMap() {
  const QString pgm = QFileDialog::getSaveFileName(
      this, tr("Export map"), QDir::home().filePath("map.pgm"), tr("PGM map (*.pgm)"));
  if (!pgm.isEmpty()) guarded([&] { writeMapFiles(pgm); }, pgm);
}

void MainWindow::exportTexture() {
  const QString png =
      QFileDialog::getSaveFileName(this, tr("Export texture map"),
                                   QDir::home().filePath("texture.png"), tr("PNG image (*.png)"));
  if (!png.isEmpty()) guarded([&] { writeTextureFile(png); }, png);
}

void MainWindow::exportTrajectories() {
  const QString folder = QFileDialog::getExistingDirectory(this, tr("Export trajectories to"));
  if (!folder.isEmpty()) guarded([&] { writeTrajectories(folder); }, folder);
}

void MainWindow::exportReport() {
  const QString file = QFileDialog::getSaveFileName(
      this, tr("Export run report"), QDir::home().filePath("report.json"), tr("JSON (*.json)"));
  if (!file.isEmpty()) writeReport(file);  // answered by SessionController::reportWritten
}

void MainWindow::guarded(const std::function<void()>& write, const QString& target) {
  try {
    write();
    statusBar()->showMessage(tr("Wrote %1").arg(target), 8000);
  } catch (const std::exception& e) {
    showError(tr("Export failed"), QString::fromUtf8(e.what()));
  }
}

}  // namespace pfslam
