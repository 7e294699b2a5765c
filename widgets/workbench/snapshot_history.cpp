#include "workbench/snapshot_history.h"

#include <algorithm>

namespace pfslam {

namespace {

std::size_t textureBytes(const TextureImage& t) {
  return t.colour.total() * t.colour.elemSize() + t.observed.total() * t.observed.elemSize();
}

// Bytes of `s` plus its grid/texture unless `previous` already holds the same ones.
std::size_t frameSnapshotBytes(const SnapshotPtr& s, const SnapshotPtr& previous) {
  if (!s) return 0;
  std::size_t bytes = SnapshotHistory::snapshotBytes(*s);
  if (s->grid && (!previous || previous->grid != s->grid))
    bytes += SnapshotHistory::gridBytes(*s->grid);
  if (s->texture && (!previous || previous->texture != s->texture))
    bytes += textureBytes(*s->texture);
  return bytes;
}

std::size_t frameBytes(const RunFrame& f, const RunFrame* previous) {
  return frameSnapshotBytes(f.primary, previous ? previous->primary : nullptr) +
         frameSnapshotBytes(f.compared, previous ? previous->compared : nullptr) + sizeof(RunFrame);
}

}  // namespace

SnapshotHistory::SnapshotHistory(std::size_t budgetBytes) : budget_(budgetBytes) {}

void SnapshotHistory::clear(std::size_t initialStride) {
  std::lock_guard lock(mutex_);
  frames_.clear();
  stride_ = std::max<std::size_t>(1, initialStride);
  bytes_ = 0;
}

bool SnapshotHistory::wants(std::size_t step) const {
  std::lock_guard lock(mutex_);
  return step % stride_ == 0;
}

void SnapshotHistory::add(const RunFramePtr& frame) {
  if (!frame) return;
  std::lock_guard lock(mutex_);
  if (!frames_.empty() && frames_.back()->done >= frame->done) return;  // replayed step
  bytes_ += frameBytes(*frame, frames_.empty() ? nullptr : frames_.back().get());
  frames_.push_back(frame);
  while (bytes_ > budget_ && frames_.size() > 1) thinLocked();
}

void SnapshotHistory::thinLocked() {
  stride_ *= 2;
  std::vector<RunFramePtr> kept;
  kept.reserve(frames_.size() / 2 + 1);
  for (const auto& f : frames_)
    if (f->done % stride_ == 0) kept.push_back(f);
  // Keep at least the newest frame so the timeline never empties during a run.
  if (kept.empty()) kept.push_back(frames_.back());
  frames_ = std::move(kept);
  bytes_ = recountLocked();
}

std::size_t SnapshotHistory::recountLocked() const {
  std::size_t total = 0;
  const RunFrame* previous = nullptr;
  for (const auto& f : frames_) {
    total += frameBytes(*f, previous);
    previous = f.get();
  }
  return total;
}

std::size_t SnapshotHistory::size() const {
  std::lock_guard lock(mutex_);
  return frames_.size();
}

std::size_t SnapshotHistory::stride() const {
  std::lock_guard lock(mutex_);
  return stride_;
}

std::size_t SnapshotHistory::bytes() const {
  std::lock_guard lock(mutex_);
  return bytes_;
}

RunFramePtr SnapshotHistory::at(std::size_t i) const {
  std::lock_guard lock(mutex_);
  return i < frames_.size() ? frames_[i] : nullptr;
}

std::optional<std::size_t> SnapshotHistory::indexAtOrBefore(std::size_t step) const {
  std::lock_guard lock(mutex_);
  std::optional<std::size_t> found;
  for (std::size_t i = 0; i < frames_.size() && frames_[i]->done <= step; ++i) found = i;
  return found;
}

std::optional<std::size_t> SnapshotHistory::indexAtOrBeforeTime(double t) const {
  std::lock_guard lock(mutex_);
  if (frames_.empty()) return std::nullopt;
  std::size_t found = 0;
  for (std::size_t i = 0; i < frames_.size() && frames_[i]->t <= t; ++i) found = i;
  return found;
}

std::size_t SnapshotHistory::snapshotBytes(const Snapshot& s) {
  return sizeof(Snapshot) + s.particles.capacity() * sizeof(Pose2) +
         s.weights.capacity() * sizeof(double) + s.trajectory.capacity() * sizeof(TimedPose) +
         s.scanWorld.capacity() * sizeof(Eigen::Vector2f) + s.engine.capacity();
}

std::size_t SnapshotHistory::gridBytes(const GridImage& g) {
  return sizeof(GridImage) + g.logOdds.capacity() * sizeof(float) +
         g.tiles.capacity() * sizeof(g.tiles[0]) +
         (g.tiled() ? g.storedCells() * sizeof(float) : 0);
}

}  // namespace pfslam
