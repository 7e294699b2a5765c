#include "slam/run_session.h"

#include <algorithm>
#include <chrono>

namespace pfslam {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kProgressEvery = 256;

}  // namespace

RunSession::RunSession(DatasetPtr dataset, std::vector<std::unique_ptr<SlamEngine>> engines,
                       const EventStreamOptions& streamOptions)
    : dataset_(std::move(dataset)), engines_(std::move(engines)) {
  events_ = buildEventStream(*dataset_, streamOptions);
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
