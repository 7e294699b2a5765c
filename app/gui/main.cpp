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
#include <string>

#include "bridge/vtk_view_widget.h"
#include "common/version.h"
#include "workbench/fps_probe.h"
#include "workbench/main_window.h"

namespace {

struct Options {
  QCommandLineOption demo{"demo", "Open the built-in demo world and start the run."};
  QCommandLineOption run{"run", "Start the run as soon as the dataset is open."};
  QCommandLineOption measure{
      "measure-fps",
      "Run the demo (or the dataset given) at full speed, measure the map view's frames per "
      "second and the UI event-loop latency for SECONDS, print them and quit.",
      "SECONDS"};
  QCommandLineOption sideBySide{
      "side-by-side", "Start in the side-by-side comparison layout (two maps, linked cameras)."};

  void addTo(QCommandLineParser& parser) const {
    parser.setApplicationDescription("PF-SLAM Workbench: particle-filter SLAM for 2D LiDAR");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOptions({demo, run, measure, sideBySide});
    parser.addPositionalArgument("dataset", "Dataset file or folder (default: the demo world).",
                                 "[dataset]");
  }
};

void setApplicationNames() {
  QCoreApplication::setApplicationName("pfslam-workbench");
  QCoreApplication::setOrganizationName("pfslam");
  QCoreApplication::setApplicationVersion(QString::fromStdString(pfslam::versionString()));
}

// --help and --version are answered without a display: a QCoreApplication parses them
// (QCommandLineParser::process prints and exits) before any window system is opened.
void answerWithoutDisplay(int argc, char** argv, const Options& options) {
  bool asked = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    asked = asked || a == "-h" || a == "--help" || a == "--help-all" || a == "-v" ||
            a == "--version" || a == "-?";
  }
  if (!asked) return;
  QCoreApplication core(argc, argv);
  setApplicationNames();
  QCommandLineParser parser;
  options.addTo(parser);
  parser.process(core);  // exits after printing
}

}  // namespace

int main(int argc, char** argv) {
  const Options options;
  answerWithoutDisplay(argc, argv, options);
  pfslam::VtkViewWidget::setDefaultSurfaceFormat();  // before the QApplication exists
  QApplication app(argc, argv);
  setApplicationNames();
  QCommandLineParser parser;
  options.addTo(parser);
  parser.process(app);
  pfslam::StartupOptions startup;
  const QStringList positional = parser.positionalArguments();
  if (!positional.isEmpty()) startup.path = positional.first();
  startup.autoRun =
      parser.isSet(options.demo) || parser.isSet(options.run) || parser.isSet(options.measure);
  if (parser.isSet(options.demo)) startup.path = "demo";
  startup.sideBySide = parser.isSet(options.sideBySide);
  double measureSeconds = 0.0;
  if (parser.isSet(options.measure)) {
    bool ok = false;
    measureSeconds = parser.value(options.measure).toDouble(&ok);
    if (!ok || measureSeconds <= 0.0 || measureSeconds > 3600.0) {
      std::fprintf(stderr, "--measure-fps: expected seconds in (0, 3600], got '%s'\n",
                   qPrintable(parser.value(options.measure)));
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
