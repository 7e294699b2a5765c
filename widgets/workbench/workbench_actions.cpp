#include "workbench/workbench_actions.h"

#include <QAction>
#include <QApplication>
#include <QIcon>
#include <QKeySequence>
#include <QStyle>

namespace pfslam {

namespace {

QAction* makeAction(QObject* owner, const QString& text, const QKeySequence& key,
                    const QString& tip, QStyle::StandardPixmap icon = QStyle::SP_CustomBase) {
  auto* action = new QAction(text, owner);
  action->setShortcut(key);
  const QString keyText = key.toString(QKeySequence::NativeText);
  action->setToolTip(keyText.isEmpty() ? tip : QString("%1 (%2)").arg(tip, keyText));
  action->setStatusTip(tip);
  if (icon != QStyle::SP_CustomBase) action->setIcon(QApplication::style()->standardIcon(icon));
  return action;
}

}  // namespace

WorkbenchActions WorkbenchActions::create(QObject* owner) {
  WorkbenchActions a;
  a.openFolder =
      makeAction(owner, QObject::tr("Open &folder…"), QKeySequence(QObject::tr("Ctrl+Shift+O")),
                 QObject::tr("Open a dataset folder"), QStyle::SP_DirOpenIcon);
  a.openFile = makeAction(owner, QObject::tr("&Open file…"), QKeySequence::Open,
                          QObject::tr("Open a dataset file"), QStyle::SP_DialogOpenButton);
  a.openDemo =
      makeAction(owner, QObject::tr("Open &demo world"), QKeySequence(QObject::tr("Ctrl+D")),
                 QObject::tr("Open the built-in simulated world"), QStyle::SP_ComputerIcon);
  a.openSweep =
      makeAction(owner, QObject::tr("Open s&weep…"), QKeySequence(QObject::tr("Ctrl+Shift+W")),
                 QObject::tr("Open a sweep folder (pfslam sweep --out) in the Sweeps view"),
                 QStyle::SP_FileDialogDetailedView);
  a.openProject = makeAction(
      owner, QObject::tr("Open p&roject…"), QKeySequence(QObject::tr("Ctrl+Shift+P")),
      QObject::tr("Open a project folder: its finished runs are listed in the Runs view, new "
                  "runs are saved there"),
      QStyle::SP_DirOpenIcon);
  a.quit = makeAction(owner, QObject::tr("&Quit"), QKeySequence::Quit,
                      QObject::tr("Quit the workbench"));
  a.runPause = makeAction(owner, QObject::tr("&Run"), QKeySequence(Qt::Key_Space),
                          QObject::tr("Run or pause the SLAM run"), QStyle::SP_MediaPlay);
  a.step = makeAction(owner, QObject::tr("&Step"), QKeySequence(Qt::Key_S),
                      QObject::tr("Advance to the end of the next scan update"),
                      QStyle::SP_MediaSkipForward);
  a.restart =
      makeAction(owner, QObject::tr("R&estart"), QKeySequence(Qt::Key_R),
                 QObject::tr("Start the run over from the first event"), QStyle::SP_BrowserReload);
  a.fit = makeAction(owner, QObject::tr("&Fit view"), QKeySequence(Qt::Key_F),
                     QObject::tr("Fit the map view to the data"));
  a.follow = makeAction(owner, QObject::tr("F&ollow robot"), QKeySequence(QObject::tr("Shift+F")),
                        QObject::tr("Keep the robot in view: the map re-centres on it when it "
                                    "nears the edge"));
  a.follow->setCheckable(true);
  a.measure = makeAction(owner, QObject::tr("&Measure"), QKeySequence(Qt::Key_M),
                         QObject::tr("Drag on the map to measure a distance (m) and a "
                                     "direction (degrees from +x)"));
  a.measure->setCheckable(true);
  a.sideBySide = makeAction(owner, QObject::tr("&Side by side"), QKeySequence(Qt::Key_C),
                            QObject::tr("Dead reckoning and particle filter side by side "
                                        "(linked cameras) instead of overlaid"));
  a.sideBySide->setCheckable(true);
  a.exportFigure = makeAction(
      owner, QObject::tr("&Export figure…"), QKeySequence(QObject::tr("Ctrl+E")),
      QObject::tr("Export the map view or a plot as PNG, SVG or PDF"), QStyle::SP_DialogSaveButton);
  a.exportMap = makeAction(owner, QObject::tr("Export &map (PGM + YAML)…"),
                           QKeySequence(QObject::tr("Ctrl+M")),
                           QObject::tr("Write the occupancy grid as a ROS map_server map"));
  a.exportTrajectories = makeAction(owner, QObject::tr("Export &trajectories (TUM)…"),
                                    QKeySequence(QObject::tr("Ctrl+T")),
                                    QObject::tr("Write the PF and DR trajectories as TUM files"));
  a.exportTexture = makeAction(
      owner, QObject::tr("Export te&xture map (PNG)…"), QKeySequence(),
      QObject::tr(
          "Write the floor texture map (RGB-D or stereo) as a PNG in the map's orientation"));
  a.exportReport = makeAction(owner, QObject::tr("Export run &report…"),
                              QKeySequence(QObject::tr("Ctrl+Shift+R")),
                              QObject::tr("Write the run report (JSON)"));
  a.about =
      makeAction(owner, QObject::tr("&About"), QKeySequence(), QObject::tr("About the workbench"));
  return a;
}

void WorkbenchActions::showRunning(bool running) const {
  runPause->setText(running ? QObject::tr("&Pause") : QObject::tr("&Run"));
  runPause->setIcon(
      QApplication::style()->standardIcon(running ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

}  // namespace pfslam
