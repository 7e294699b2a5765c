#pragma once
// The workbench window as the GUI tests in tests/widgets open it (GL: under xvfb-run):
// QSettings in a throw-away folder, a MainWindow on a dataset at a given size, shown and
// waited for until its run has a first frame, and window pictures for PFSLAM_SCREENS_DIR.
#include <QSize>
#include <QString>

#include <filesystem>
#include <memory>

class QWidget;

namespace pfslam {
class MainWindow;
}

namespace pfslam::test {

// How long the helpers wait for the window's run (milliseconds): a loaded machine and
// ASan builds run the first steps slowly.
constexpr int kWorkbenchWaitMs = 120000;

// QSettings in INI files under `folder` for organisation "pfslam-tests" and application
// `application`, cleared; with a `project` folder, the Runs dock saves there.
void useTestSettings(const std::filesystem::path& folder, const QString& application,
                     const std::filesystem::path& project = {});

// A MainWindow opening `dataset`, resized to `size` and shown; null when the window is
// not exposed or its run has no first frame (a primary snapshot over a counted number of
// events) within kWorkbenchWaitMs.
std::unique_ptr<MainWindow> openWorkbench(const std::filesystem::path& dataset, QSize size);

// Makes `window` the active window, as a window manager would on a click: asks the X
// server for the input focus, again every second; when no focus arrives within 10 s
// (Xvfb has no window manager and ignores a request whose timestamp is
// older than its last focus change), sets Qt's active window directly. True when active.
bool activateWindow(QWidget& window);

// Saves `window`'s picture as $PFSLAM_SCREENS_DIR/<name> when the variable is set.
void saveScreen(QWidget& window, const char* name);

}  // namespace pfslam::test
