#pragma once
// RunSession: feeds one event stream to several engines side by side (DESIGN.md, Data
// flow), with a progress callback and a stop token; used by `pfslam run` and the GUI's
// worker, which can also advance it in slices.
#include <cstddef>
#include <memory>
#include <stop_token>
#include <string>
#include <vector>

#include "common/progress.h"
#include "data/event_stream.h"
#include "slam/slam_engine.h"

namespace pfslam {

// Totals of one engine over a run.
struct EngineRunStats {
  std::string engine;
  std::size_t steps = 0;
  std::size_t scanUpdates = 0;
  std::size_t resamples = 0;
  double neffMin = 0.0;  // over scan updates
  double neffMean = 0.0;
  double neffMax = 0.0;
  // rbpf's adaptive odometry prior over the updates that report it (StepStats::priorScale):
  // how many did, the mean and largest scale, how many had a scale above 1, and the
  // running offset variance at the last of them (odometry σ²).
  std::size_t priorUpdates = 0;
  double priorScaleMean = 0.0;
  double priorScaleMax = 0.0;
  std::size_t priorGrownUpdates = 0;
  double offsetVariance = 0.0;
  double predictMs = 0.0, updateMs = 0.0, mapMs = 0.0, resampleMs = 0.0, textureMs = 0.0;
  double wallSeconds = 0.0;  // time spent in this engine's step()
};

class RunSession {
 public:
  RunSession(DatasetPtr dataset, std::vector<std::unique_ptr<SlamEngine>> engines,
             const EventStreamOptions& streamOptions = {});

  const DatasetPtr& dataset() const { return dataset_; }
  const std::vector<Event>& events() const { return events_; }
  std::size_t position() const { return position_; }
  bool finished() const { return position_ >= events_.size(); }

  std::size_t engineCount() const { return engines_.size(); }
  SlamEngine& engine(std::size_t i) { return *engines_.at(i); }
  const SlamEngine& engine(std::size_t i) const { return *engines_.at(i); }
  // The engine named `name`, or nullptr.
  SlamEngine* find(const std::string& name);
  const EngineRunStats& stats(std::size_t i) const { return stats_.at(i); }

  // Feeds up to `maxEvents` further events (0 = all remaining) to every engine; stops
  // early when `stop` is requested. Returns the number of events fed.
  std::size_t advance(std::size_t maxEvents, std::stop_token stop = {});
  // Runs to the end, calling `progress` every few events; returns false when cancelled.
  bool run(const ProgressFn& progress = {}, std::stop_token stop = {});
  // Starts every engine over from the first event.
  void restart();

  double wallSeconds() const { return wallSeconds_; }
  // Dataset time covered by the events fed so far (seconds).
  double datasetSecondsProcessed() const;

 private:
  void feed(const Event& event);

  DatasetPtr dataset_;
  std::vector<std::unique_ptr<SlamEngine>> engines_;
  std::vector<Event> events_;
  std::vector<EngineRunStats> stats_;
  std::size_t position_ = 0;
  double wallSeconds_ = 0.0;
};

}  // namespace pfslam
