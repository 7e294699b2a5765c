#pragma once
// SlamWorker: the worker object of the GUI (DESIGN.md, Threading). Moved to its own
// QThread, it loads datasets and owns the run: slam's RunSession driving the particle
// filter ("pf") and dead reckoning ("dr") over the same events. Commands arrive as
// queued signals; frames leave through the FrameMailbox (latest wins) with a
// frameAvailable() notification, per-step statistics as batches, and every k-th step's
// frame goes into the SnapshotHistory for the timeline.
//
// The run advances on a QTimer in the worker thread, at most kSliceMs of work per
// slice, so queued commands (pause, new settings) are handled between slices. Paced
// speeds (×1, ×10) consume the events whose dataset time the scaled wall clock reached.
#include <memory>
#include <stop_token>
#include <vector>

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include "data/dataset.h"
#include "workbench/metatypes.h"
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
  static constexpr int kPublishEveryMs = 30;  // at most one live frame per interval
  static constexpr int kPacedTickMs = 10;     // timer interval at ×1 / ×10
  // Recorded frames per run before the memory budget thins them (initial stride).
  static constexpr std::size_t kTargetRecorded = 400;

  SlamWorker(std::shared_ptr<FrameMailbox> mailbox, std::shared_ptr<SnapshotHistory> history);
  ~SlamWorker() override;

  // Thread-safe: stops a load or run in progress for good (the window is closing).
  void requestStop();

 public slots:
  // Loads a dataset ("demo" = the built-in world) and starts a new session on it with
  // the current settings; on failure the current dataset and run stay as they were.
  void openDataset(const QString& path, bool autoRun);
  // New settings: the run restarts from the first event (running on if it ran).
  void setSettings(const pfslam::RunSettings& settings);
  void run();
  void pause();
  // Advances to the end of the next scan update (one filter step), then pauses.
  void stepOnce();
  void restart();
  // 0 = as fast as possible, else dataset seconds per wall-clock second.
  void setSpeed(double factor);
  // Writes slam's run report (report.json of `pfslam run`) of the run so far, with io's
  // atomic JSON writer; answers with reportWritten().
  void writeReport(const QString& file, const QString& preset);

 signals:
  void loadStarted(const QString& path);
  void datasetOpened(pfslam::DatasetPtr dataset, const QString& path, const QString& summary);
  void openFailed(const QString& path, const QString& message);
  // A new frame is in the mailbox (sent only when the previous one was taken).
  void frameAvailable();
  void statsAvailable(pfslam::StepBatchPtr batch);
  void runningChanged(bool running);
  void runFinished();
  void runFailed(const QString& message);
  // `error` is empty on success.
  void reportWritten(const QString& file, const QString& error);

 private:
  // A new session on `dataset` with the current settings; its engines report each
  // step's statistics into the two taps.
  struct PreparedRun {
    std::unique_ptr<RunSession> session;
    std::shared_ptr<std::vector<StepStats>> pfTap;
    std::shared_ptr<std::vector<StepStats>> drTap;
  };
  PreparedRun prepareRun(const DatasetPtr& dataset) const;
  void beginRun(PreparedRun prepared);
  void tick();
  // Feeds one event; false (and the run paused) when an engine threw.
  bool stepEvent();
  void publish(bool force);
  RunFramePtr frameNow();
  void flushStats();
  void setRunning(bool running);
  void restartPacing();

  std::shared_ptr<FrameMailbox> mailbox_;
  std::shared_ptr<SnapshotHistory> history_;
  std::stop_source stop_;
  QTimer* timer_;
  QElapsedTimer pacingClock_;
  QElapsedTimer sincePublish_;
  double pacingStartT_ = 0.0;  // dataset time when pacing (re)started
  DatasetPtr dataset_;
  RunSettings settings_;
  std::unique_ptr<RunSession> session_;
  std::shared_ptr<std::vector<StepStats>> pfTap_;
  std::shared_ptr<std::vector<StepStats>> drTap_;
  std::shared_ptr<StepBatch> pending_;
  RunFramePtr lastFrame_;
  double speed_ = 0.0;
  bool running_ = false;  // touched by the worker thread only
};

}  // namespace pfslam
