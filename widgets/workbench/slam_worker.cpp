// TBB first: its headers use `emit` as a name, which Qt defines as a macro.
#include <oneapi/tbb/task_arena.h>

#include "workbench/slam_worker.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <exception>
#include <limits>

#include <QTimer>

#include <thread>

#if defined(__linux__)
#include <sys/resource.h>
#include <unistd.h>
#endif

#include "common/error.h"
#include "datasets/open_dataset.h"
#include "eval/relations.h"
#include "export/report_writer.h"
#include "io/dataset_summary.h"
#include "io/laser_usability.h"
#include "runs/run_capture.h"
#include "slam/engine_factory.h"
#include "slam/run_report.h"
#include "slam/run_session.h"
#include "workbench/frame_mailbox.h"
#include "workbench/snapshot_history.h"
#include "workbench/stats_tap_engine.h"

namespace pfslam {

void SlamWorker::lowerThreadPriority() {
#if defined(__linux__)
  // Linux nice values are per thread: only the worker (and the threads it creates).
  const auto tid = static_cast<id_t>(gettid());
  errno = 0;
  const int current = getpriority(PRIO_PROCESS, tid);
  if (errno == 0) setpriority(PRIO_PROCESS, tid, std::min(19, current + kNice));
#endif
}

struct SlamWorker::Arena {
  tbb::task_arena arena{engineThreads()};
};

int SlamWorker::engineThreads() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()) - 1);
}

SlamWorker::SlamWorker(std::shared_ptr<FrameMailbox> mailbox,
                       std::shared_ptr<SnapshotHistory> history)
    : mailbox_(std::move(mailbox)),
      history_(std::move(history)),
      arena_(std::make_unique<Arena>()),
      timer_(new QTimer(this)) {
  // A child of the worker, so it moves to the worker thread with it.
  timer_->setInterval(0);
  connect(timer_, &QTimer::timeout, this, &SlamWorker::tick);
}

// requestStop() runs on the main thread; the worker is deleted on its own thread after
// QThread::quit()/wait(), an ordering inside uninstrumented Qt that ThreadSanitizer
// cannot see. Both take stopMutex_, so the order is explicit: the last request_stop()
// happens before stop_ is destroyed (and a real race would still show).
SlamWorker::~SlamWorker() {
  const std::lock_guard lock(stopMutex_);
}

void SlamWorker::requestStop() {
  const std::lock_guard lock(stopMutex_);
  stop_.request_stop();
}

void SlamWorker::openDataset(const QString& path, bool autoRun) {
  if (stop_.stop_requested()) return;
  emit loadStarted(path);
  try {
    OpenedDataset opened;
    opened.path = path;
    DatasetPtr dataset;
    arena_->arena.execute([&] {
      dataset = std::make_shared<const Dataset>(
          pfslam::openDataset(path.toStdString(), LoadOptions{}, {}, stop_.get_token()));
    });
    // The check `pfslam run` makes: a laser the filters cannot use leaves dead reckoning.
    std::string laserProblem;
    try {
      checkLaserUsable(*dataset);
    } catch (const DataError& e) {
      laserProblem = e.what();
    }
    opened.laserProblem = QString::fromStdString(laserProblem);
    opened.settings = settingsFor(*dataset, laserProblem, opened.preset, opened.warning);
    // The run is built once, with the preset the GUI will show (may throw: the current
    // dataset and run are kept).
    PreparedRun prepared = prepareRun(dataset, opened.settings, laserProblem);
    opened.summary = QString::fromStdString(summaryText(summarizeDataset(*dataset)));
    RelationsPtr relations;
    if (const auto file = relationsFileFor(dataset->sourcePath); !file.empty()) {
      opened.relationsFile = QString::fromStdString(file.string());
      try {
        relations = std::make_shared<const std::vector<Relation>>(readRelations(file));
      } catch (const std::exception& e) {
        opened.warning = QString::fromUtf8(e.what());
      }
    }
    opened.relations = relations;
    setRunning(false);
    dataset_ = std::move(dataset);
    relations_ = std::move(relations);
    settings_ = opened.settings;
    datasetPath_ = path;
    laserProblem_ = laserProblem;
    preset_ = opened.preset;
    opened.dataset = dataset_;
    emit datasetOpened(opened);
    beginRun(std::move(prepared));
    if (autoRun) run();
  } catch (const Cancelled&) {
    // The window is closing; nothing to report.
  } catch (const std::exception& e) {
    emit openFailed(path, QString::fromUtf8(e.what()));
  }
}

RunSettings SlamWorker::settingsFor(const Dataset& dataset, const std::string& laserProblem,
                                    QString& preset, QString& warning) const {
  RunSettings settings = settings_;  // the engines chosen stay
  settings.timeBegin = 0.0;
  settings.timeEnd = std::numeric_limits<double>::infinity();
  try {
    const auto file = findPreset(presetForFormat(dataset.format));
    std::vector<std::string> renamed;  // keys of an older preset, migrated
    settings.slam = loadSlamOptions(file, &renamed);
    preset = QString::fromStdString(file.filename().string());
    for (const auto& w : renamed)
      warning += (warning.isEmpty() ? "" : "; ") + QString::fromStdString(w);
  } catch (const std::exception& e) {
    settings.slam = SlamOptions{};
    preset.clear();
    warning = QString::fromUtf8(e.what());
  }
  // A dataset without LiDAR: dead reckoning alone (the particle filters need scans).
  if (const std::string reason = engineUnavailableReason(settings.primaryEngine, dataset);
      !reason.empty()) {
    warning = QString::fromStdString(settings.primaryEngine + " and the other particle filters " +
                                     "are off: " + reason + "; dead reckoning runs alone");
    settings.primaryEngine = "dr";
  }
  if (!laserProblem.empty() && settings.primaryEngine != "dr") {
    warning = QString::fromStdString(settings.primaryEngine + " and the other particle filters " +
                                     "are off: " + laserProblem + "; dead reckoning runs alone");
    settings.primaryEngine = "dr";
  }
  if (!engineUnavailableReason(settings.comparison(), dataset).empty() ||
      (!laserProblem.empty() && settings.comparison() != "dr"))
    settings.comparisonEngine.clear();
  return settings;
}

SlamWorker::PreparedRun SlamWorker::prepareRun(const DatasetPtr& dataset,
                                               const RunSettings& settings,
                                               const std::string& laserProblem) {
  for (const std::string& name : {settings.primaryEngine, settings.comparison()}) {
    if (const std::string reason = engineUnavailableReason(name, *dataset); !reason.empty())
      throw ConfigError(name + ": " + reason);
    if (!name.empty() && name != "dr" && !laserProblem.empty())
      throw ConfigError(name + ": " + laserProblem);
  }
  PreparedRun prepared;
  prepared.primaryTap = std::make_shared<std::vector<StepStats>>();
  prepared.comparedTap = std::make_shared<std::vector<StepStats>>();
  std::vector<std::unique_ptr<SlamEngine>> engines;
  engines.push_back(std::make_unique<StatsTapEngine>(
      makeEngine(settings.primaryEngine, settings.slam), prepared.primaryTap));
  if (const std::string comparison = settings.comparison(); !comparison.empty())
    engines.push_back(std::make_unique<StatsTapEngine>(makeEngine(comparison, settings.slam),
                                                       prepared.comparedTap));
  prepared.session =
      std::make_unique<RunSession>(dataset, std::move(engines), settings.streamOptions(*dataset));
  return prepared;
}

void SlamWorker::beginRun(PreparedRun prepared) {
  session_ = std::move(prepared.session);
  stepping_ = false;
  primaryTap_ = std::move(prepared.primaryTap);
  comparedTap_ = std::move(prepared.comparedTap);
  lastFrame_.reset();
  recorded_ = false;
  mailbox_->clear();
  history_->clear(std::max<std::size_t>(1, session_->events().size() / kTargetRecorded));
  pending_ = std::make_shared<StepBatch>();
  pending_->restart = true;
  pending_->particleCount = engineParticles(settings_.slam, settings_.primaryEngine);
  history_->add(frameNow());  // step 0: the state before the first event
  restartPacing();
  publish(true);
}

void SlamWorker::setSettings(const RunSettings& settings) {
  if (!dataset_) settings_ = settings;  // kept for the next dataset (its engines)
  if (!dataset_ || stop_.stop_requested()) return;
  try {
    PreparedRun prepared = prepareRun(dataset_, settings, laserProblem_);  // may throw: run kept
    settings_ = settings;
    beginRun(std::move(prepared));
  } catch (const std::exception& e) {
    setRunning(false);
    emit runFailed(QString::fromUtf8(e.what()));
  }
}

void SlamWorker::run() {
  if (!session_ || session_->finished() || stop_.stop_requested()) return;
  stepping_ = false;
  restartPacing();
  setRunning(true);
}

void SlamWorker::pause() {
  stepping_ = false;
  setRunning(false);
  publish(true);
}

void SlamWorker::stepOnce() {
  if (!session_ || stop_.stop_requested()) return;
  setRunning(false);
  if (stepping_) {
    ++stepTarget_;
    return;
  }
  stepping_ = true;
  stepTarget_ = session_->stats(0).scanUpdates + 1;
  continueStep();
}

void SlamWorker::continueStep() {
  if (!stepping_ || !session_ || stop_.stop_requested()) {
    stepping_ = false;
    return;
  }
  QElapsedTimer slice;
  slice.start();
  while (!session_->finished() && session_->stats(0).scanUpdates < stepTarget_ &&
         slice.elapsed() < kSliceMs && !stop_.stop_requested()) {
    if (!stepEvent()) {
      stepping_ = false;
      return;
    }
  }
  if (session_->finished() || session_->stats(0).scanUpdates >= stepTarget_) {
    stepping_ = false;
    publish(true);
    if (session_->finished()) finishRun();
    return;
  }
  publish(false);
  QMetaObject::invokeMethod(this, &SlamWorker::continueStep, Qt::QueuedConnection);
}

void SlamWorker::restart() {
  if (!session_) return;
  const bool wasRunning = running_;
  session_->restart();
  primaryTap_->clear();
  comparedTap_->clear();
  PreparedRun same{std::move(session_), primaryTap_, comparedTap_};
  beginRun(std::move(same));
  if (wasRunning) run();
}

void SlamWorker::setSpeed(double factor) {
  speed_ = std::max(0.0, factor);
  timer_->setInterval(speed_ > 0.0 ? kPacedTickMs : 0);
  restartPacing();
}

void SlamWorker::writeReport(const QString& file, const QString& preset) {
  try {
    if (!session_) throw Error(file.toStdString() + ": open a dataset and run first");
    writeJsonReport(file.toStdString(), buildRunReport(*session_, settings_.slam,
                                                       preset.toStdString(), relations_.get()));
    emit reportWritten(file, QString());
  } catch (const std::exception& e) {
    emit reportWritten(file, QString::fromUtf8(e.what()));
  }
}

void SlamWorker::finishRun() {
  if (!recorded_ && session_ && session_->engineCount() > 0) {
    recorded_ = true;
    try {
      RunCaptureInputs in;
      in.session = session_.get();
      in.options = &settings_.slam;
      in.datasetPath = datasetPath_.toStdString();
      in.preset = preset_.toStdString();
      in.relations = relations_.get();
      in.timeBegin = settings_.timeBegin;
      in.timeEnd = std::isfinite(settings_.timeEnd) ? settings_.timeEnd : -1.0;
      auto finished = std::make_shared<FinishedRun>();
      finished->record = std::make_shared<const RunRecord>(captureRun(in));
      finished->primary = session_->engine(0).snapshot();
      finished->compared = session_->engineCount() > 1 ? session_->engine(1).snapshot() : nullptr;
      emit runRecorded(finished);
    } catch (const std::exception& e) {
      emit runFailed(QString::fromUtf8(e.what()));
    }
  }
  emit runFinished();
}

void SlamWorker::restartPacing() {
  pacingClock_.start();
  pacingStartT_ = 0.0;
  if (session_ && !session_->events().empty()) {
    const auto& events = session_->events();
    pacingStartT_ = events[std::min(session_->position(), events.size() - 1)].t;
  }
}

void SlamWorker::setRunning(bool running) {
  if (running == running_) return;
  running_ = running;
  if (running)
    timer_->start();
  else
    timer_->stop();
  emit runningChanged(running);
}

void SlamWorker::tick() {
  if (!running_ || !session_ || stop_.stop_requested()) {
    setRunning(false);
    return;
  }
  QElapsedTimer slice;
  slice.start();
  const auto& events = session_->events();
  const double target = pacingStartT_ + speed_ * pacingClock_.elapsed() / 1000.0;
  while (!session_->finished() && slice.elapsed() < kSliceMs && !stop_.stop_requested()) {
    if (speed_ > 0.0 && events[session_->position()].t > target) break;
    if (!stepEvent()) return;
  }
  if (session_->finished()) {
    setRunning(false);
    publish(true);
    finishRun();
    return;
  }
  publish(false);
}

bool SlamWorker::stepEvent() {
  try {
    arena_->arena.execute([&] { session_->advance(1, stop_.get_token()); });
  } catch (const std::exception& e) {
    setRunning(false);
    publish(true);
    emit runFailed(QString::fromUtf8(e.what()));
    return false;
  }
  const std::size_t done = session_->position();
  if (history_->wants(done)) history_->add(frameNow());
  return true;
}

RunFramePtr SlamWorker::frameNow() {
  const std::size_t done = session_->position();
  if (lastFrame_ && lastFrame_->done == done) return lastFrame_;
  auto frame = std::make_shared<RunFrame>();
  // Engine 0 is the primary engine, engine 1 (when run) the comparison engine.
  frame->primary = session_->engineCount() > 0 ? session_->engine(0).snapshot() : nullptr;
  frame->compared = session_->engineCount() > 1 ? session_->engine(1).snapshot() : nullptr;
  const auto& events = session_->events();
  frame->done = done;
  frame->total = events.size();
  if (!events.empty()) {
    frame->tBegin = events.front().t;
    frame->tEnd = events.back().t;
    frame->t = done > 0 ? events[done - 1].t : events.front().t;
  }
  lastFrame_ = frame;
  return lastFrame_;
}

void SlamWorker::flushStats() {
  pending_->primary.insert(pending_->primary.end(), primaryTap_->begin(), primaryTap_->end());
  pending_->compared.insert(pending_->compared.end(), comparedTap_->begin(), comparedTap_->end());
  primaryTap_->clear();
  comparedTap_->clear();
  if (pending_->primary.empty() && !pending_->restart) return;
  emit statsAvailable(pending_);
  pending_ = std::make_shared<StepBatch>();
  pending_->particleCount = engineParticles(settings_.slam, settings_.primaryEngine);
}

void SlamWorker::publish(bool force) {
  if (!session_) return;
  if (!force && sincePublish_.isValid() && sincePublish_.elapsed() < kPublishEveryMs) return;
  sincePublish_.start();
  flushStats();
  if (mailbox_->post(frameNow())) emit frameAvailable();
}

}  // namespace pfslam
