#pragma once
// One run as its own process (posix_spawn): stdout discarded, stderr into a log file;
// the result carries the exit status or signal and the child's CPU time and peak RSS
// (wait4's rusage), so a crash or a kill takes one run, not the sweep.
#include <sys/types.h>

#include <filesystem>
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

// Waits for any child; returns its pid and fills `result` (wall time not set). Returns
// -1 when there is no child left.
pid_t waitAnyChild(ProcessResult& result);

// The last `maxBytes` of a file (a failed run's stderr), or "" when unreadable.
std::string fileTail(const std::filesystem::path& file, std::size_t maxBytes);

}  // namespace pfslam::sweep
