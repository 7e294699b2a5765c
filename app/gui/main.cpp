// pfslam-workbench: the Qt GUI. A thin main over pfslam_widgets' MainWindow.
//   pfslam-workbench              the demo world, ready to run
//   pfslam-workbench --demo       the demo world, running
//   pfslam-workbench PATH [--run] a dataset file or folder
#include <QApplication>
#include <QCommandLineParser>

#include "bridge/vtk_view_widget.h"
#include "common/version.h"
#include "workbench/main_window.h"

int main(int argc, char** argv) {
  pfslam::VtkViewWidget::setDefaultSurfaceFormat();  // before the QApplication exists
  QApplication app(argc, argv);
  QApplication::setApplicationName("pfslam-workbench");
  QApplication::setOrganizationName("pfslam");
  QApplication::setApplicationVersion(QString::fromStdString(pfslam::versionString()));
  QCommandLineParser parser;
  parser.setApplicationDescription("PF-SLAM Workbench: particle-filter SLAM for 2D LiDAR");
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption demo("demo", "Open the built-in demo world and start the run.");
  const QCommandLineOption run("run", "Start the run as soon as the dataset is open.");
  parser.addOption(demo);
  parser.addOption(run);
  parser.addPositionalArgument("dataset", "Dataset file or folder (default: the demo world).",
                               "[dataset]");
  parser.process(app);

  pfslam::StartupOptions startup;
  const QStringList positional = parser.positionalArguments();
  if (!positional.isEmpty()) startup.path = positional.first();
  startup.autoRun = parser.isSet(demo) || parser.isSet(run);
  if (parser.isSet(demo)) startup.path = "demo";
  pfslam::MainWindow window(startup);
  window.show();
  return QApplication::exec();
}
