// pfslam-workbench: the Qt GUI. A thin main over pfslam_widgets' MainWindow.
//   pfslam-workbench                      the demo world, ready to run
//   pfslam-workbench --demo               the demo world, running
//   pfslam-workbench PATH [--run]         a dataset file or folder
//   pfslam-workbench --measure-fps S      runs the demo at full speed for S seconds,
//                                         prints the map's frames/s and the event-loop
//                                         latency to stdout and quits (bench/gui_fps.sh)
#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include <cstdio>

#include "bridge/vtk_view_widget.h"
#include "common/version.h"
#include "workbench/fps_probe.h"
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
  const QCommandLineOption measure(
      "measure-fps",
      "Run the demo (or the dataset given) at full speed, measure the map view's frames per "
      "second and the UI event-loop latency for SECONDS, print them and quit.",
      "SECONDS");
  const QCommandLineOption sideBySide(
      "side-by-side", "Start in the side-by-side comparison layout (two maps, linked cameras).");
  parser.addOption(demo);
  parser.addOption(run);
  parser.addOption(measure);
  parser.addOption(sideBySide);
  parser.addPositionalArgument("dataset", "Dataset file or folder (default: the demo world).",
                               "[dataset]");
  parser.process(app);

  pfslam::StartupOptions startup;
  const QStringList positional = parser.positionalArguments();
  if (!positional.isEmpty()) startup.path = positional.first();
  startup.autoRun = parser.isSet(demo) || parser.isSet(run) || parser.isSet(measure);
  if (parser.isSet(demo)) startup.path = "demo";
  startup.sideBySide = parser.isSet(sideBySide);
  double measureSeconds = 0.0;
  if (parser.isSet(measure)) {
    bool ok = false;
    measureSeconds = parser.value(measure).toDouble(&ok);
    if (!ok || measureSeconds <= 0.0 || measureSeconds > 3600.0) {
      std::fprintf(stderr, "--measure-fps: expected seconds in (0, 3600], got '%s'\n",
                   qPrintable(parser.value(measure)));
      return 2;
    }
  }
  pfslam::MainWindow window(startup);
  window.show();
  if (measureSeconds > 0.0) {
    auto* probe = new pfslam::FpsProbe(window, measureSeconds);
    QObject::connect(probe, &pfslam::FpsProbe::finished, &window,
                     [&window](const pfslam::FpsReport& report) {
                       std::fputs(qPrintable(pfslam::formatFpsReport(report)), stdout);
                       std::fflush(stdout);
                       window.close();
                       QApplication::quit();
                     });
  }
  return QApplication::exec();
}
