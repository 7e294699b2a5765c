#include "workbench/session_controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/angle.h"
#include "workbench/frame_mailbox.h"
#include "workbench/slam_worker.h"
#include "workbench/snapshot_history.h"

namespace pfslam {

namespace {

// Ground-truth pose at time t (linear interpolation between the bracketing poses).
std::optional<Pose2> groundTruthAt(const GroundTruth& truth, double t) {
  const auto& poses = truth.poses;
  if (poses.empty() || t < poses.front().t || t > poses.back().t) return std::nullopt;
  const auto it = std::lower_bound(poses.begin(), poses.end(), t,
                                   [](const TimedPose& p, double time) { return p.t < time; });
  if (it == poses.begin()) return it->pose;
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double span = b.t - a.t;
  return interpolate(a.pose, b.pose, span > 0.0 ? (t - a.t) / span : 0.0);
}

}  // namespace

SessionController::SessionController(QObject* parent)
    : QObject(parent),
      mailbox_(std::make_shared<FrameMailbox>()),
      history_(std::make_shared<SnapshotHistory>()),
      worker_(new SlamWorker(mailbox_, history_)) {
  registerWorkbenchMetaTypes();
  thread_.setObjectName("pfslam-worker");
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  // Runs in the worker thread as it starts: the views keep priority over the run.
  connect(&thread_, &QThread::started, &thread_, &SlamWorker::lowerThreadPriority,
          Qt::DirectConnection);
  repaint_.setSingleShot(true);
  repaint_.setInterval(kRepaintMs);
  connect(&repaint_, &QTimer::timeout, this, &SessionController::onRepaintTimer);
  connectWorker();
  thread_.start();
}

SessionController::~SessionController() {
  shutdown();
}

void SessionController::connectWorker() {
  const auto queued = Qt::QueuedConnection;
  connect(this, &SessionController::openRequested, worker_, &SlamWorker::openDataset, queued);
  connect(this, &SessionController::settingsRequested, worker_, &SlamWorker::setSettings, queued);
  connect(this, &SessionController::runRequested, worker_, &SlamWorker::run, queued);
  connect(this, &SessionController::pauseRequested, worker_, &SlamWorker::pause, queued);
  connect(this, &SessionController::stepRequested, worker_, &SlamWorker::stepOnce, queued);
  connect(this, &SessionController::restartRequested, worker_, &SlamWorker::restart, queued);
  connect(this, &SessionController::speedRequested, worker_, &SlamWorker::setSpeed, queued);
  connect(this, &SessionController::reportRequested, worker_, &SlamWorker::writeReport, queued);
  connect(worker_, &SlamWorker::reportWritten, this, &SessionController::reportWritten, queued);

  connect(worker_, &SlamWorker::frameAvailable, this, &SessionController::onFrameAvailable, queued);
  connect(worker_, &SlamWorker::statsAvailable, this, &SessionController::onStats, queued);
  connect(worker_, &SlamWorker::loadStarted, this, &SessionController::loadStarted, queued);
  connect(worker_, &SlamWorker::datasetOpened, this, &SessionController::onDatasetOpened, queued);
  connect(worker_, &SlamWorker::openFailed, this, &SessionController::openFailed, queued);
  connect(worker_, &SlamWorker::runRecorded, this, &SessionController::runRecorded, queued);
  connect(worker_, &SlamWorker::runFinished, this, &SessionController::runFinished, queued);
  connect(worker_, &SlamWorker::runFailed, this, &SessionController::runFailed, queued);
  connect(
      worker_, &SlamWorker::runningChanged, this,
      [this](bool running) {
        running_ = running;
        rateClock_.start();
        rateDone_ = latest_ ? latest_->done : 0;
        emit runningChanged(running);
      },
      queued);
}

void SessionController::shutdown() {
  if (shutDown_) return;
  shutDown_ = true;
  repaint_.stop();
  worker_->requestStop();  // thread-safe: a load or slice in progress returns soon
  thread_.quit();
  thread_.wait();
}

void SessionController::openDataset(const QString& path, bool autoRun) {
  emit openRequested(path, autoRun);
}
void SessionController::setSettings(const RunSettings& settings) {
  primaryEngine_ = settings.primaryEngine;
  comparisonEngine_ = settings.comparison();
  emit settingsRequested(settings);
}
void SessionController::run() {
  emit runRequested();
}
void SessionController::pause() {
  emit pauseRequested();
}
void SessionController::togglePause() {
  running_ ? pause() : run();
}
void SessionController::stepOnce() {
  emit stepRequested();
}
void SessionController::restart() {
  emit restartRequested();
}
void SessionController::setSpeed(double factor) {
  emit speedRequested(factor);
}
void SessionController::writeReport(const QString& file, const QString& preset) {
  emit reportRequested(file, preset);
}

void SessionController::onFrameAvailable() {
  // Coalesce: at most one repaint per kRepaintMs however fast the worker runs. A frame
  // that arrives after a quiet interval is shown at once (no added latency); one that
  // arrives sooner waits for the rest of the interval, and the mailbox keeps only the
  // newest.
  if (repaint_.isActive()) return;
  const qint64 since = sinceEmit_.isValid() ? sinceEmit_.elapsed() : kRepaintMs;
  if (since >= kRepaintMs) {
    onRepaintTimer();
    return;
  }
  repaint_.start(static_cast<int>(kRepaintMs - since));
}

void SessionController::onRepaintTimer() {
  emitFrame();
}

void SessionController::emitFrame() {
  RunFramePtr frame = mailbox_->take();
  if (!frame) return;
  if (!latest_ || frame->done < latest_->done) {
    rateClock_.start();
    rateDone_ = frame->done;
  }
  latest_ = std::move(frame);
  // Events per wall-clock second, smoothed, for the ETA.
  const double elapsed = rateClock_.isValid() ? rateClock_.elapsed() / 1000.0 : 0.0;
  if (elapsed > 0.5 && latest_->done > rateDone_) {
    const double rate = (latest_->done - rateDone_) / elapsed;
    eventsPerSecond_ = eventsPerSecond_ > 0.0 ? 0.7 * eventsPerSecond_ + 0.3 * rate : rate;
    rateClock_.start();
    rateDone_ = latest_->done;
  }
  sinceEmit_.start();
  emit frameReady(latest_);
}

double SessionController::etaSeconds() const {
  if (!latest_ || !running_ || eventsPerSecond_ <= 0.0) return -1.0;
  return static_cast<double>(latest_->total - std::min(latest_->total, latest_->done)) /
         eventsPerSecond_;
}

void SessionController::onStats(const StepBatchPtr& batch) {
  if (!batch) return;
  if (batch->restart) {
    ++runsStarted_;
    primaryHistory_ = RunHistory{primaryEngine_, 0, {}};
    comparedHistory_ = RunHistory{comparisonEngine_, 0, {}};
    // The worker cleared the mailbox before it sent this batch, so the mailbox holds
    // nothing or the new run's first frame (which may already have been taken and
    // shown when two restarts came in quick succession).
    latest_ = mailbox_->peek();
    eventsPerSecond_ = 0.0;
  }
  for (std::size_t i = 0; i < batch->primary.size(); ++i) {
    if (!batch->primary[i].updated) continue;  // plots are per scan update
    appendHistory(primaryHistory_, batch->primary[i]);
    if (i < batch->compared.size()) appendHistory(comparedHistory_, batch->compared[i]);
  }
  primaryHistory_.particleCount = batch->particleCount;
  emit historyGrew();
}

void SessionController::appendHistory(RunHistory& history, const StepStats& stats) const {
  double position = std::numeric_limits<double>::quiet_NaN();
  double heading = position;
  if (dataset_ && dataset_->groundTruth) {
    if (const auto truth = groundTruthAt(*dataset_->groundTruth, stats.t)) {
      position = std::hypot(stats.bestPose.x - truth->x, stats.bestPose.y - truth->y);
      heading = std::abs(wrapAngle(stats.bestPose.theta - truth->theta));
    }
  }
  history.add(stats, position, heading);
}

void SessionController::onDatasetOpened(const OpenedDataset& opened) {
  opened_ = opened;
  dataset_ = opened.dataset;
  primaryEngine_ = opened.settings.primaryEngine;
  comparisonEngine_ = opened.settings.comparison();
  primaryHistory_ = RunHistory{primaryEngine_, 0, {}};
  comparedHistory_ = RunHistory{comparisonEngine_, 0, {}};
  latest_.reset();
  emit datasetOpened(dataset_, opened.path, opened.summary);
}

}  // namespace pfslam
