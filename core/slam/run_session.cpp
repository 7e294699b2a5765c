#include "slam/run_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "common/error.h"

namespace pfslam {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kProgressEvery = 256;

// A time window that leaves a LiDAR dataset without scans is a mistake, not an empty run
// (the loaders refuse the same window in the CLI: io/load_options.cpp). Times in the
// message are seconds after the dataset's first time stamp.
void checkWindowHoldsScans(const Dataset& dataset, const std::vector<Event>& events,
                           const EventStreamOptions& o) {
  const bool windowed =
      o.startTime > EventStreamOptions{}.startTime || o.endTime < EventStreamOptions{}.endTime;
  if (!windowed || dataset.scans.empty()) return;
  if (std::any_of(events.begin(), events.end(),
                  [](const Event& e) { return e.kind == EventKind::Scan; }))
    return;
  const double start = dataset.startTime();
  double lastScan = 0.0;
  for (const Scan& scan : dataset.scans) lastScan = std::max(lastScan, scan.t - start);
  std::ostringstream msg;
  msg << "time range " << std::max(0.0, o.startTime - start) << " to ";
  if (o.endTime < EventStreamOptions{}.endTime)
    msg << o.endTime - start;
  else
    msg << "the end";
  msg << " s after the first time stamp holds none of the " << dataset.scans.size()
      << " scans (they end at " << lastScan << " s)";
  throw ConfigError(msg.str());
}

// Folds one update's adaptive-prior figures into the run totals.
void addPriorScale(const StepStats& s, EngineRunStats& t) {
  t.priorScaleMax = std::max(t.priorScaleMax, s.priorScale);
  t.priorScaleMean += (s.priorScale - t.priorScaleMean) / static_cast<double>(++t.priorUpdates);
  if (s.priorScale > 1.0) ++t.priorGrownUpdates;
  t.offsetVariance = s.offsetVariance;
}

}  // namespace

RunSession::RunSession(DatasetPtr dataset, std::vector<std::unique_ptr<SlamEngine>> engines,
                       const EventStreamOptions& streamOptions)
    : dataset_(std::move(dataset)), engines_(std::move(engines)) {
  events_ = buildEventStream(*dataset_, streamOptions);
  checkWindowHoldsScans(*dataset_, events_, streamOptions);
  restart();
}

SlamEngine* RunSession::find(const std::string& name) {
  for (auto& e : engines_) {
    if (e->name() == name) return e.get();
  }
  return nullptr;
}

void RunSession::restart() {
  stats_.assign(engines_.size(), EngineRunStats{});
  for (std::size_t i = 0; i < engines_.size(); ++i) {
    engines_[i]->reset(dataset_);
    stats_[i].engine = engines_[i]->name();
  }
  position_ = 0;
  wallSeconds_ = 0.0;
}

void RunSession::feed(const Event& event) {
  for (std::size_t i = 0; i < engines_.size(); ++i) {
    const auto start = Clock::now();
    const StepStats s = engines_[i]->step(event);
    EngineRunStats& t = stats_[i];
    t.wallSeconds += std::chrono::duration<double>(Clock::now() - start).count();
    ++t.steps;
    t.predictMs += s.predictMs;
    t.updateMs += s.updateMs;
    t.mapMs += s.mapMs;
    t.resampleMs += s.resampleMs;
    t.textureMs += s.textureMs;
    if (s.resampled) ++t.resamples;
    if (s.updated) {
      t.neffMin = t.scanUpdates == 0 ? s.neff : std::min(t.neffMin, s.neff);
      t.neffMax = std::max(t.neffMax, s.neff);
      t.neffMean += (s.neff - t.neffMean) / static_cast<double>(++t.scanUpdates);
    }
    if (std::isfinite(s.priorScale)) addPriorScale(s, t);
  }
}

std::size_t RunSession::advance(std::size_t maxEvents, std::stop_token stop) {
  const auto start = Clock::now();
  const std::size_t end =
      maxEvents == 0 ? events_.size() : std::min(events_.size(), position_ + maxEvents);
  std::size_t fed = 0;
  while (position_ < end && !stop.stop_requested()) {
    feed(events_[position_++]);
    ++fed;
  }
  wallSeconds_ += std::chrono::duration<double>(Clock::now() - start).count();
  return fed;
}

bool RunSession::run(const ProgressFn& progress, std::stop_token stop) {
  while (!finished()) {
    if (!reportProgress(progress, stop, position_, events_.size())) return false;
    advance(kProgressEvery, stop);
  }
  return reportProgress(progress, stop, position_, events_.size());
}

double RunSession::datasetSecondsProcessed() const {
  if (position_ == 0) return 0.0;
  return events_[position_ - 1].t - events_.front().t;
}

}  // namespace pfslam
