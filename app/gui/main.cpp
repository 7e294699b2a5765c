// pfslam-workbench: the Qt GUI.
#include <QApplication>
#include <QCommandLineParser>
#include <QLabel>
#include <QMainWindow>

#include "common/version.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("pfslam-workbench");
  QApplication::setOrganizationName("pfslam");
  QApplication::setApplicationVersion(QString::fromStdString(pfslam::versionString()));
  QCommandLineParser parser;
  parser.setApplicationDescription("PF-SLAM Workbench: particle-filter SLAM for 2D LiDAR");
  parser.addHelpOption();
  parser.addVersionOption();
  QCommandLineOption demo("demo", "Open the built-in demo world.");
  parser.addOption(demo);
  parser.process(app);
  QMainWindow window;
  window.setWindowTitle("PF-SLAM Workbench");
  window.setCentralWidget(new QLabel("PF-SLAM Workbench"));
  window.resize(1280, 800);
  window.show();
  return QApplication::exec();
}
