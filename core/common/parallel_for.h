#pragma once
// parallelFor / parallelForRange: tbb::parallel_for over the indices [begin, end), with
// the happens-before edges of TBB's task hand-off made visible to ThreadSanitizer.
//
// Why: Debian's libtbb is not built with -fsanitize=thread, so TSan cannot see that a
// task starts after the spawning thread's writes, nor that parallel_for returns after
// every task's writes; in the `tsan` preset it reported those as races (hundreds per
// workbench test: the particles written by the tasks, read by the caller afterwards).
// Under TSan the caller releases an edge before the loop that each task acquires, and
// each task releases one that the caller acquires after the loop (__tsan_release and
// __tsan_acquire, TSan's annotations for synchronisation it cannot see). These are
// exactly the guarantees tbb::parallel_for documents; elsewhere they compile to nothing.
// Every parallel loop in core/ goes through here, so a race between two tasks, or
// between a task and code that runs outside the loop, is still reported.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cstddef>
#include <utility>

#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define PFSLAM_TSAN_ANNOTATIONS 1
#endif
#endif
#if !defined(PFSLAM_TSAN_ANNOTATIONS) && defined(__SANITIZE_THREAD__)
#define PFSLAM_TSAN_ANNOTATIONS 1
#endif

#ifdef PFSLAM_TSAN_ANNOTATIONS
extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);
#endif

namespace pfslam {
namespace detail {

// One synchronisation object per loop: its address is what TSan's clocks attach to.
struct LoopEdges {
  char start = 0;   // caller → tasks
  char finish = 0;  // tasks → caller
#ifdef PFSLAM_TSAN_ANNOTATIONS
  void release(char& edge) {
    __tsan_release(&edge);
  }
  void acquire(char& edge) {
    __tsan_acquire(&edge);
  }
#else
  void release(char&) {}
  void acquire(char&) {}
#endif
};

}  // namespace detail

// body(first, last) for consecutive chunks of at least `grain` indices that together
// cover [begin, end) once; chunks run concurrently on TBB's threads (or the arena the
// caller runs in).
template <class Body>
void parallelForRange(std::size_t begin, std::size_t end, std::size_t grain, Body&& body) {
  detail::LoopEdges edges;
  edges.release(edges.start);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, grain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      edges.acquire(edges.start);
                      body(r.begin(), r.end());
                      edges.release(edges.finish);
                    });
  edges.acquire(edges.finish);
}

// body(i) for every index of [begin, end), concurrently; `grain` as above.
template <class Body>
void parallelFor(std::size_t begin, std::size_t end, std::size_t grain, Body&& body) {
  parallelForRange(begin, end, grain, [&](std::size_t first, std::size_t last) {
    for (std::size_t i = first; i != last; ++i) body(i);
  });
}

}  // namespace pfslam
