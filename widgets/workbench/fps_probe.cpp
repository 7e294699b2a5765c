#include "workbench/fps_probe.h"

#include <algorithm>
#include <cmath>

#include "plots/plots_panel.h"
#include "workbench/main_window.h"
#include "workbench/map_view.h"
#include "workbench/session_controller.h"

namespace pfslam {

QString formatFpsReport(const FpsReport& r) {
  return QString(
             "measured_s: %1\n"
             "map_frames: %2\n"
             "map_fps: %3\n"
             "event_loop_latency_ms_mean: %4\n"
             "event_loop_latency_ms_p95: %5\n"
             "event_loop_latency_ms_max: %6\n"
             "ui_ms_per_s_map_update: %7\n"
             "ui_ms_per_s_map_render: %8\n"
             "ui_ms_per_s_plots: %9\n"
             "run_events_per_s: %10\n"
             "run_restarts: %11\n")
      .arg(r.seconds, 0, 'f', 1)
      .arg(r.frames)
      .arg(r.fps, 0, 'f', 1)
      .arg(r.latencyMeanMs, 0, 'f', 2)
      .arg(r.latencyP95Ms, 0, 'f', 2)
      .arg(r.latencyMaxMs, 0, 'f', 2)
      .arg(r.mapUpdateMs, 0, 'f', 1)
      .arg(r.mapPaintMs, 0, 'f', 1)
      .arg(r.plotsMs, 0, 'f', 1)
      .arg(r.eventsPerSecond, 0, 'f', 0)
      .arg(r.restarts);
}

FpsProbe::FpsProbe(MainWindow& window, double seconds, double warmupSeconds)
    : QObject(&window), window_(window), seconds_(seconds), warmup_(warmupSeconds) {
  ticker_.setTimerType(Qt::PreciseTimer);
  ticker_.setInterval(kTickMs);
  connect(&ticker_, &QTimer::timeout, this, &FpsProbe::tick);
  SessionController& session = window_.session();
  connect(&session, &SessionController::runningChanged, this, [this](bool running) {
    if (!running || started_) return;
    started_ = true;
    QTimer::singleShot(static_cast<int>(warmup_ * 1000), this, &FpsProbe::begin);
  });
  connect(&session, &SessionController::runFinished, this, [this] {
    // Keep a run in progress for the whole measurement.
    if (!started_) return;
    ++restarts_;
    window_.session().restart();
    window_.session().run();
  });
  connect(&session, &SessionController::frameReady, this, &FpsProbe::onFrame);
}

void FpsProbe::begin() {
  measuring_ = true;
  frames0_ = window_.mapView()->paintCount();
  update0_ = window_.mapView()->updateMs();
  paint0_ = window_.mapView()->paintMs();
  plots0_ = window_.plotsPanel()->rebuildMs();
  const RunFramePtr frame = window_.session().latestFrame();
  lastDone_ = frame ? frame->done : 0;
  events_ = 0.0;
  restarts_ = 0;
  lateness_.clear();
  clock_.start();
  sinceTick_.start();
  ticker_.start();
  QTimer::singleShot(static_cast<int>(seconds_ * 1000), this, &FpsProbe::end);
}

void FpsProbe::tick() {
  const double elapsed = sinceTick_.nsecsElapsed() / 1e6;
  sinceTick_.start();
  lateness_.push_back(std::max(0.0, elapsed - kTickMs));
}

void FpsProbe::onFrame() {
  if (!measuring_) return;
  const RunFramePtr frame = window_.session().latestFrame();
  if (!frame) return;
  events_ += static_cast<double>(frame->done >= lastDone_ ? frame->done - lastDone_ : frame->done);
  lastDone_ = frame->done;
}

void FpsProbe::end() {
  ticker_.stop();
  measuring_ = false;
  FpsReport r;
  r.seconds = clock_.elapsed() / 1000.0;
  const double s = std::max(r.seconds, 1e-3);
  r.frames = window_.mapView()->paintCount() - frames0_;
  r.fps = static_cast<double>(r.frames) / s;
  if (!lateness_.empty()) {
    std::vector<double> sorted = lateness_;
    std::sort(sorted.begin(), sorted.end());
    double sum = 0.0;
    for (double v : sorted) sum += v;
    r.latencyMeanMs = sum / static_cast<double>(sorted.size());
    r.latencyP95Ms =
        sorted[static_cast<std::size_t>(0.95 * static_cast<double>(sorted.size() - 1))];
    r.latencyMaxMs = sorted.back();
  }
  r.mapUpdateMs = (window_.mapView()->updateMs() - update0_) / s;
  r.mapPaintMs = (window_.mapView()->paintMs() - paint0_) / s;
  r.plotsMs = (window_.plotsPanel()->rebuildMs() - plots0_) / s;
  r.eventsPerSecond = events_ / s;
  r.restarts = restarts_;
  emit finished(r);
}

}  // namespace pfslam
