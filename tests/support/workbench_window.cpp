#include "support/workbench_window.h"

#include <QApplication>
#include <QCoreApplication>
#include <QSettings>
#include <QTest>

#include <cstdlib>

#include "workbench/main_window.h"
#include "workbench/session_controller.h"

namespace pfslam::test {

void useTestSettings(const std::filesystem::path& folder, const QString& application,
                     const std::filesystem::path& project) {
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
                     QString::fromStdString(folder.string()));
  QCoreApplication::setOrganizationName("pfslam-tests");
  QCoreApplication::setApplicationName(application);
  QSettings().clear();
  if (!project.empty())
    QSettings().setValue("runs/project", QString::fromStdString(project.string()));
}

std::unique_ptr<MainWindow> openWorkbench(const std::filesystem::path& dataset, QSize size) {
  StartupOptions startup;
  startup.path = QString::fromStdString(dataset.string());
  auto window = std::make_unique<MainWindow>(startup);
  window->resize(size);
  window->show();
  if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
  const bool open = QTest::qWaitFor(
      [&] {
        const RunFramePtr f = window->session().latestFrame();
        return f && f->primary && f->total > 0;
      },
      kWorkbenchWaitMs);
  return open ? std::move(window) : nullptr;
}

bool activateWindow(QWidget& window) {
  constexpr int kRetryMs = 1000;
  constexpr int kFocusWaitMs = 10000;
  bool active = window.isActiveWindow();
  for (int waited = 0; waited < kFocusWaitMs && !active; waited += kRetryMs) {
    window.activateWindow();
    active = QTest::qWaitFor([&] { return window.isActiveWindow(); }, kRetryMs);
  }
  if (!active) QApplication::setActiveWindow(&window);
  return window.isActiveWindow();
}

void saveScreen(QWidget& window, const char* name) {
  if (const char* dir = std::getenv("PFSLAM_SCREENS_DIR"))
    window.grab().save(QString("%1/%2").arg(dir, name));
}

}  // namespace pfslam::test
