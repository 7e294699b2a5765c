#pragma once
// One run as its own process: stdout discarded, stderr into a log file; the result
// carries the exit status or signal and the child's CPU time and peak RSS (wait4's
// rusage), so a crash or a kill takes one run, not the sweep. Either a new program
// (posix_spawn of `pfslam run ...`) or a fork of the sweep process that calls the run
// in-process: the fork skips loading the executable and its ~200 shared libraries
// (0.28 s of CPU per run on the 2-core machine, measured), which is only safe while the
// sweep process has a single thread (a forked child has only the forking thread).
#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace pfslam::sweep {

struct ProcessResult {
  int exitStatus = -1;      // exit code, or -1 when killed by a signal
  int signal = 0;           // the terminating signal, 0 when it exited
  double cpuSeconds = 0.0;  // user + system
  double wallSeconds = 0.0;
  long peakRssKiB = 0;
  bool ok() const { return exitStatus == 0; }
};

// Starts `exe args...` with stderr appended to `stderrFile`; returns its pid. Throws
// Error when the process cannot be started.
pid_t spawnProcess(const std::filesystem::path& exe, const std::vector<std::string>& args,
                   const std::filesystem::path& stderrFile);

// Forks; the child points stdin and stdout at /dev/null and stderr at `stderrFile`
// (unchanged when empty), calls `body` and exits with its result (1 when it throws),
// without running the parent's static destructors. Returns the child's pid; throws
// Error when fork fails.
pid_t forkProcess(const std::filesystem::path& stderrFile, const std::function<int()>& body);

// Whether this process has exactly one thread (/proc/self/task), i.e. may fork and keep
// working in the child.
bool singleThreaded();

// Whether a live run process holds the lock on its stderr log `log` (every process
// started by spawnProcess or forkProcess locks its log until it exits).
bool runLogLocked(const std::filesystem::path& log);

// While alive, SIGINT, SIGTERM and SIGHUP sent to this process are passed on to the
// run processes registered with trackChild, then end this process as they would have:
// the runs end with their sweep also when only the sweep was signalled (`kill PID`),
// not only on Ctrl+C (which reaches the whole process group).
class SignalForwarding {
 public:
  SignalForwarding();
  ~SignalForwarding();
  SignalForwarding(const SignalForwarding&) = delete;
  SignalForwarding& operator=(const SignalForwarding&) = delete;
};
void trackChild(pid_t pid);
void untrackChild(pid_t pid);

// Waits for the child `pid`; returns its exit status, or -1 when it was killed.
int waitChild(pid_t pid);

// Waits for any child; returns its pid and fills `result` (wall time not set). Returns
// -1 when there is no child left.
pid_t waitAnyChild(ProcessResult& result);

// The last `maxBytes` of a file (a failed run's stderr), or "" when unreadable.
std::string fileTail(const std::filesystem::path& file, std::size_t maxBytes);

}  // namespace pfslam::sweep
