#pragma once
// FrameMailbox: latest-wins hand-over of RunFrames from the worker thread to the GUI
// (PlotJuggler style). The worker posts every frame it produces; only the newest is
// kept, and a notification is needed only when the GUI has taken the previous one, so
// a slow GUI never makes a queue of stale frames grow. The mutex guards a pointer swap.
#include <mutex>

#include "workbench/run_frame.h"

namespace pfslam {

class FrameMailbox {
 public:
  // Stores `frame` as the newest; returns true when the reader must be notified (it
  // had taken everything posted before).
  bool post(RunFramePtr frame);
  // The newest frame (null when none was posted since the last take()).
  RunFramePtr take();
  // The newest frame without clearing it.
  RunFramePtr peek() const;
  void clear();

 private:
  mutable std::mutex mutex_;
  RunFramePtr frame_;
  RunFramePtr lastTaken_;
  bool unread_ = false;  // guarded by mutex_: a frame was posted since the last take()
};

}  // namespace pfslam
