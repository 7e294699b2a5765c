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
  // Coalesce: the frame is taken when the timer fires, so at most one repaint per
  // kRepaintMs however fast the worker runs.
  if (!repaint_.isActive()) repaint_.start();
}

void SessionController::onRepaintTimer() {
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
    pfHistory_.entries.clear();
    drHistory_.entries.clear();
    latest_.reset();
    eventsPerSecond_ = 0.0;
  }
  for (std::size_t i = 0; i < batch->pf.size(); ++i) {
    if (!batch->pf[i].updated) continue;  // plots are per scan update
    appendHistory(pfHistory_, batch->pf[i]);
    if (i < batch->dr.size()) appendHistory(drHistory_, batch->dr[i]);
  }
  pfHistory_.particleCount = batch->particleCount;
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

void SessionController::onDatasetOpened(DatasetPtr dataset, const QString& path,
                                        const QString& summary) {
  dataset_ = std::move(dataset);
  pfHistory_ = RunHistory{"pf", 0, {}};
  drHistory_ = RunHistory{"dr", 0, {}};
  latest_.reset();
  emit datasetOpened(dataset_, path, summary);
}

}  // namespace pfslam
