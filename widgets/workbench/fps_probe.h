#pragma once
// FpsProbe: measures how responsive the workbench stays while a run goes on (for
// `pfslam-workbench --measure-fps SECONDS` and bench/gui_fps.sh): map frames rendered
// per second, the UI event loop's latency (how late a 10 ms precise timer fires), and
// where the UI thread's time went (scene updates, map rendering, chart rebuilds). It
// waits for the run to start, skips a warm-up, and restarts the run whenever it ends
// so that the whole window measures a run in progress.
#include <vector>

#include <QElapsedTimer>
#include <QMetaType>
#include <QObject>
#include <QString>
#include <QTimer>

namespace pfslam {

class MainWindow;

struct FpsReport {
  double seconds = 0.0;  // measured wall time
  long long frames = 0;  // map frames rendered (VtkViewWidget::renderFrame)
  double fps = 0.0;
  double latencyMeanMs = 0.0;  // event-loop latency: timer lateness
  double latencyP95Ms = 0.0;
  double latencyMaxMs = 0.0;
  double mapUpdateMs = 0.0;  // UI-thread time per second of measurement
  double mapPaintMs = 0.0;
  double plotsMs = 0.0;
  double eventsPerSecond = 0.0;  // run progress
  int restarts = 0;
};

// One line per figure, "key: value" (stable for scripts).
QString formatFpsReport(const FpsReport& report);

class FpsProbe : public QObject {
  Q_OBJECT
 public:
  static constexpr int kTickMs = 10;

  FpsProbe(MainWindow& window, double seconds, double warmupSeconds = 1.0);

 signals:
  void finished(const pfslam::FpsReport& report);

 private:
  void begin();
  void tick();
  void end();
  void onFrame();

  MainWindow& window_;
  double seconds_;
  double warmup_;
  bool started_ = false;
  bool measuring_ = false;
  QTimer ticker_;
  QElapsedTimer clock_;
  QElapsedTimer sinceTick_;
  std::vector<double> lateness_;
  long long frames0_ = 0;
  double update0_ = 0.0, paint0_ = 0.0, plots0_ = 0.0;
  std::size_t lastDone_ = 0;
  double events_ = 0.0;
  int restarts_ = 0;
};

}  // namespace pfslam

Q_DECLARE_METATYPE(pfslam::FpsReport)
