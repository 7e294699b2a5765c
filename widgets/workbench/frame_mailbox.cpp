#include "workbench/frame_mailbox.h"

#include <utility>

namespace pfslam {

bool FrameMailbox::post(RunFramePtr frame) {
  std::lock_guard lock(mutex_);
  frame_ = std::move(frame);
  const bool notify = !unread_;
  unread_ = true;
  return notify;
}

RunFramePtr FrameMailbox::take() {
  std::lock_guard lock(mutex_);
  RunFramePtr frame = std::move(frame_);
  frame_.reset();
  unread_ = false;
  if (frame) lastTaken_ = frame;
  return frame;
}

RunFramePtr FrameMailbox::peek() const {
  std::lock_guard lock(mutex_);
  return frame_ ? frame_ : lastTaken_;
}

void FrameMailbox::clear() {
  std::lock_guard lock(mutex_);
  frame_.reset();
  lastTaken_.reset();
  unread_ = false;
}

}  // namespace pfslam
