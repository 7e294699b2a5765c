#pragma once
// The main window's actions with their shortcuts (Space run/pause, S step, R restart,
// Ctrl+O open, Ctrl+Shift+W open sweep, F fit, Shift+F follow robot, Ctrl+E export, …), created
// once and shared by menus, toolbar and the playback panel.
#include <QObject>

class QAction;

namespace pfslam {

struct WorkbenchActions {
  QAction* openFolder = nullptr;
  QAction* openFile = nullptr;
  QAction* openDemo = nullptr;
  QAction* openSweep = nullptr;    // a `pfslam sweep --out` folder, into the Sweeps dock
  QAction* openProject = nullptr;  // the project folder whose runs the Runs dock lists
  QAction* quit = nullptr;
  QAction* runPause = nullptr;
  QAction* step = nullptr;
  QAction* restart = nullptr;
  QAction* fit = nullptr;
  QAction* follow = nullptr;
  QAction* measure = nullptr;
  QAction* sideBySide = nullptr;
  QAction* exportFigure = nullptr;
  QAction* exportMap = nullptr;
  QAction* exportTrajectories = nullptr;
  QAction* exportTexture = nullptr;
  QAction* exportReport = nullptr;
  QAction* about = nullptr;

  // Creates every action as a child of `owner`.
  static WorkbenchActions create(QObject* owner);
  // Shows "Run" or "Pause" on the run/pause action.
  void showRunning(bool running) const;
};

}  // namespace pfslam
