#pragma once
// Progress reporting for long core loops (DESIGN.md, Threading):
// the callback gets (done, total) and returns false to cancel.
#include <cstddef>
#include <functional>
#include <stop_token>

namespace pfslam {

using ProgressFn = std::function<bool(std::size_t done, std::size_t total)>;

// Returns false when the loop must stop (stop requested or callback said cancel).
inline bool reportProgress(const ProgressFn& progress, const std::stop_token& stop,
                           std::size_t done, std::size_t total) {
  if (stop.stop_requested()) return false;
  return !progress || progress(done, total);
}

}  // namespace pfslam
