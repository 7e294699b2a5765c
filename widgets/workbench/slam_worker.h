#pragma once
// SlamWorker: the worker object of the GUI (DESIGN.md, Threading). Moved to its own
// QThread, it loads datasets and owns the run: slam's RunSession driving the primary
// engine (the particle filter, "pf", by default) and the comparison engine (dead
// reckoning, "dr", by default; any of slam's engineNames()) over the same events.
// Opening a dataset applies its family's preset (demo.json, carmen.json, …) and builds
// the run once with it; the GUI shows the settings it was built with. Commands arrive as
// queued signals; frames leave through the FrameMailbox (latest wins) with a
// frameAvailable() notification, per-step statistics as batches, and every k-th step's
// frame goes into the SnapshotHistory for the timeline.
//
// The run advances on a QTimer in the worker thread, at most kSliceMs of work per
// slice, so queued commands (pause, new settings) are handled between slices. Paced
// speeds (×1, ×10) consume the events whose dataset time the scaled wall clock reached.
//
// The views come first: the engines' parallel loops (TBB) run in an arena one thread
// smaller than the machine (at least one), so a full-speed run leaves a core to the GUI
// thread and the OpenGL rasteriser, and on Linux the worker thread lowers its own
// scheduling priority (nice +kNice, lowerThreadPriority()).
#include <memory>
#include <mutex>
#include <stop_token>
#include <vector>

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include "data/dataset.h"
#include "workbench/metatypes.h"
#include "workbench/opened_dataset.h"
#include "workbench/run_frame.h"
#include "workbench/run_settings.h"

class QTimer;

namespace pfslam {

class FrameMailbox;
class RunSession;
class SnapshotHistory;

class SlamWorker : public QObject {
  Q_OBJECT
 public:
  static constexpr int kSliceMs = 15;         // work per timer slice
  static constexpr int kPublishEveryMs = 20;  // at most one live frame per interval
  static constexpr int kPacedTickMs = 10;     // timer interval at ×1 / ×10
  // Recorded frames per run before the memory budget thins them (initial stride).
  static constexpr std::size_t kTargetRecorded = 400;
  static constexpr int kNice = 5;

  // Lowers the calling thread's priority by kNice (Linux; elsewhere nothing). Called in
  // the worker thread when it starts.
  static void lowerThreadPriority();
  // Threads the engines' parallel loops use: hardware threads − 1, at least 1.
  static int engineThreads();

  SlamWorker(std::shared_ptr<FrameMailbox> mailbox, std::shared_ptr<SnapshotHistory> history);
  ~SlamWorker() override;

  // Thread-safe: stops a load or run in progress for good (the window is closing).
  void requestStop();

 public slots:
  // Loads a dataset ("demo" = the built-in world) and starts a new session on it with
  // its family's preset, the full time range and the current engines (datasetOpened
  // carries them); on failure the current dataset and run stay as they were.
  void openDataset(const QString& path, bool autoRun);
  // New settings: the run restarts from the first event (running on if it ran).
  void setSettings(const pfslam::RunSettings& settings);
  void run();
  void pause();
  // Advances to the end of the next scan update (one filter step), then pauses. The step
  // runs in slices of kSliceMs, each re-queued on the worker's event loop, so a long gap
  // between updates still answers pause, new settings and closing; a step asked for while
  // one is under way goes one update further.
  void stepOnce();
  void restart();
  // 0 = as fast as possible, else dataset seconds per wall-clock second.
  void setSpeed(double factor);
  // Writes slam's run report (report.json of `pfslam run`) of the run so far, with io's
  // atomic JSON writer; answers with reportWritten().
  void writeReport(const QString& file, const QString& preset);

 signals:
  void loadStarted(const QString& path);
  void datasetOpened(const pfslam::OpenedDataset& opened);
  void openFailed(const QString& path, const QString& message);
  // A new frame is in the mailbox (sent only when the previous one was taken).
  void frameAvailable();
  void statsAvailable(pfslam::StepBatchPtr batch);
  void runningChanged(bool running);
  void runFinished();
  // The record of the run that just reached its end (once per run; before runFinished).
  void runRecorded(pfslam::FinishedRunPtr run);
  void runFailed(const QString& message);
  // `error` is empty on success.
  void reportWritten(const QString& file, const QString& error);

 private:
  // A new session on `dataset` with `settings`; its engines (primary, then the
  // comparison engine) report each step's statistics into the two taps.
  struct PreparedRun {
    std::unique_ptr<RunSession> session;
    std::shared_ptr<std::vector<StepStats>> primaryTap;
    std::shared_ptr<std::vector<StepStats>> comparedTap;
  };
  // Throws ConfigError when an engine cannot run on the dataset (no LiDAR, or the
  // particle filters on a laser `laserProblem` rules out).
  static PreparedRun prepareRun(const DatasetPtr& dataset, const RunSettings& settings,
                                const std::string& laserProblem);
  // The dataset family's preset over the current settings (engines kept, full range;
  // dead reckoning alone when the dataset has no LiDAR or an unusable one).
  RunSettings settingsFor(const Dataset& dataset, const std::string& laserProblem, QString& preset,
                          QString& warning) const;
  void beginRun(PreparedRun prepared);
  void tick();
  // One slice of the step under way; re-queues itself until the step is done.
  void continueStep();
  // Feeds one event; false (and the run paused) when an engine threw.
  bool stepEvent();
  void publish(bool force);
  RunFramePtr frameNow();
  void flushStats();
  void setRunning(bool running);
  void restartPacing();
  // At the end of the run: emits runRecorded (once per run) and runFinished.
  void finishRun();

  std::shared_ptr<FrameMailbox> mailbox_;
  std::shared_ptr<SnapshotHistory> history_;
  std::mutex stopMutex_;  // orders requestStop() before the destructor (see there)
  std::stop_source stop_;
  struct Arena;  // a tbb::task_arena of engineThreads() threads (TBB stays out of Qt headers)
  std::unique_ptr<Arena> arena_;
  QTimer* timer_;
  QElapsedTimer pacingClock_;
  QElapsedTimer sincePublish_;
  double pacingStartT_ = 0.0;  // dataset time when pacing (re)started
  DatasetPtr dataset_;
  RelationsPtr relations_;
  QString datasetPath_;       // as opened ("demo")
  QString preset_;            // preset file the dataset's run started from
  std::string laserProblem_;  // the open dataset's (OpenedDataset::laserProblem)
  RunSettings settings_;
  bool recorded_ = false;  // the current run's record was sent
  std::unique_ptr<RunSession> session_;
  std::shared_ptr<std::vector<StepStats>> primaryTap_;
  std::shared_ptr<std::vector<StepStats>> comparedTap_;
  std::shared_ptr<StepBatch> pending_;
  RunFramePtr lastFrame_;
  double speed_ = 0.0;
  bool running_ = false;        // touched by the worker thread only
  bool stepping_ = false;       // a step is under way (worker thread only)
  std::size_t stepTarget_ = 0;  // the primary engine's scanUpdates that ends the step
};

}  // namespace pfslam
