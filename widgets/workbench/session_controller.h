#pragma once
// SessionController: the GUI side of the worker thread. It starts the QThread with
// its SlamWorker, forwards commands as queued signals, takes frames from the mailbox
// and emits them to the views at most once per kRepaintMs (latest wins: a frame that
// arrives sooner waits on a single-shot timer for the rest of the interval, newer
// frames replace it), keeps the run's statistics for the plots, and stops the thread
// cleanly (stop token, QThread::quit + wait) when destroyed.
//
// primaryHistory()/latestFrame()->primary are the primary engine's (the particle filter by
// default), comparedHistory()/->compared the comparison engine's (dead reckoning by default); each
// RunHistory's `engine` names the engine.
#include <memory>

#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <QTimer>

#include "data/dataset.h"
#include "slam/run_history.h"
#include "workbench/metatypes.h"
#include "workbench/opened_dataset.h"
#include "workbench/run_frame.h"

namespace pfslam {

class FrameMailbox;
class SlamWorker;
class SnapshotHistory;

class SessionController : public QObject {
  Q_OBJECT
 public:
  static constexpr int kRepaintMs = 30;

  explicit SessionController(QObject* parent = nullptr);
  ~SessionController() override;

  // Stops the worker and joins its thread; idempotent. Called before the window closes.
  void shutdown();
  bool threadFinished() const { return thread_.isFinished(); }
  const QThread* thread() const { return &thread_; }

  RunFramePtr latestFrame() const { return latest_; }
  DatasetPtr dataset() const { return dataset_; }
  // The dataset open now, the settings its run was built with, its relations.
  const OpenedDataset& opened() const { return opened_; }
  RelationsPtr relations() const { return opened_.relations; }
  const SnapshotHistory& history() const { return *history_; }
  const RunHistory& primaryHistory() const { return primaryHistory_; }
  const RunHistory& comparedHistory() const { return comparedHistory_; }
  bool running() const { return running_; }
  // Runs the worker has started (each new dataset, settings change or restart counts
  // one): opening a dataset builds exactly one.
  std::size_t runsStarted() const { return runsStarted_; }
  // Estimated wall-clock seconds to the end of the run, < 0 when unknown.
  double etaSeconds() const;

 public slots:
  void openDataset(const QString& path, bool autoRun);
  void setSettings(const pfslam::RunSettings& settings);
  void run();
  void pause();
  void togglePause();
  void stepOnce();
  void restart();
  void setSpeed(double factor);
  // Asks the worker for slam's run report; the answer is reportWritten().
  void writeReport(const QString& file, const QString& preset);

 signals:
  // To the worker (queued).
  void openRequested(const QString& path, bool autoRun);
  void settingsRequested(const pfslam::RunSettings& settings);
  void runRequested();
  void pauseRequested();
  void stepRequested();
  void restartRequested();
  void speedRequested(double factor);
  void reportRequested(const QString& file, const QString& preset);

  // To the views.
  void frameReady(pfslam::RunFramePtr frame);
  void historyGrew();
  void loadStarted(const QString& path);
  void datasetOpened(pfslam::DatasetPtr dataset, const QString& path, const QString& summary);
  void openFailed(const QString& path, const QString& message);
  void runningChanged(bool running);
  void runFinished();
  // A run reached its end: its record (before runFinished).
  void runRecorded(pfslam::FinishedRunPtr run);
  void runFailed(const QString& message);
  void reportWritten(const QString& file, const QString& error);

 private:
  void connectWorker();
  void onFrameAvailable();
  void onRepaintTimer();
  void onStats(const pfslam::StepBatchPtr& batch);
  void onDatasetOpened(const pfslam::OpenedDataset& opened);
  void emitFrame();
  void appendHistory(RunHistory& history, const StepStats& stats) const;

  QThread thread_;
  std::shared_ptr<FrameMailbox> mailbox_;
  std::shared_ptr<SnapshotHistory> history_;
  SlamWorker* worker_;  // lives in thread_, deleted on thread finish
  QTimer repaint_;
  RunFramePtr latest_;
  DatasetPtr dataset_;
  OpenedDataset opened_;
  std::string primaryEngine_ = "pf";
  std::string comparisonEngine_ = "dr";
  QElapsedTimer sinceEmit_;
  RunHistory primaryHistory_;
  RunHistory comparedHistory_;
  QElapsedTimer rateClock_;
  std::size_t rateDone_ = 0;
  double eventsPerSecond_ = 0.0;
  std::size_t runsStarted_ = 0;
  bool running_ = false;
  bool shutDown_ = false;
};

}  // namespace pfslam
