#include "sweep/run_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>

#include "common/error.h"

extern char** environ;

namespace pfslam::sweep {

namespace {

constexpr int kForwarded[] = {SIGINT, SIGTERM, SIGHUP};
constexpr std::size_t kMaxTracked = 1024;  // runs at once; more are not signalled
std::atomic<pid_t> gChildren[kMaxTracked];
struct sigaction gPrevious[3];

void forwardSignal(int sig) {  // async-signal-safe: atomics, kill, signal, raise
  for (auto& child : gChildren) {
    const pid_t pid = child.load();
    if (pid > 0) kill(pid, sig);
  }
  signal(sig, SIG_DFL);
  raise(sig);  // delivered when the handler returns: the default action ends us
}

// The stderr log of a run, truncated, with an exclusive flock that the run process holds
// until it exits (runLogLocked() sees it). -1 when it cannot be opened.
int openLockedLog(const std::filesystem::path& file) {
  const int fd = open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd >= 0) flock(fd, LOCK_EX | LOCK_NB);  // a new, truncated log: nobody else holds it
  return fd;
}

}  // namespace

SignalForwarding::SignalForwarding() {
  struct sigaction action {};
  action.sa_handler = forwardSignal;
  sigemptyset(&action.sa_mask);
  for (std::size_t i = 0; i < 3; ++i) sigaction(kForwarded[i], &action, &gPrevious[i]);
}

SignalForwarding::~SignalForwarding() {
  for (std::size_t i = 0; i < 3; ++i) sigaction(kForwarded[i], &gPrevious[i], nullptr);
}

void trackChild(pid_t pid) {
  for (auto& child : gChildren) {
    pid_t empty = 0;
    if (child.compare_exchange_strong(empty, pid)) return;
  }
}

void untrackChild(pid_t pid) {
  for (auto& child : gChildren) {
    pid_t mine = pid;
    if (child.compare_exchange_strong(mine, 0)) return;
  }
}

bool runLogLocked(const std::filesystem::path& log) {
  const int fd = open(log.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool locked = flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  close(fd);
  return locked;
}

pid_t spawnProcess(const std::filesystem::path& exe, const std::vector<std::string>& args,
                   const std::filesystem::path& stderrFile) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  const int err = openLockedLog(stderrFile);
  if (err >= 0) {
    posix_spawn_file_actions_adddup2(&actions, err, STDERR_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderrFile.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  std::vector<std::string> argvStore{exe.string()};
  argvStore.insert(argvStore.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argvStore) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err >= 0) close(err);  // the child's copy keeps the lock until it exits
  if (rc != 0) throw Error("cannot start " + exe.string() + ": " + std::strerror(rc));
  return pid;
}

pid_t forkProcess(const std::filesystem::path& stderrFile, const std::function<int()>& body) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = fork();
  if (pid < 0) throw Error(std::string("cannot fork a run process: ") + std::strerror(errno));
  if (pid > 0) return pid;
  for (const int sig : kForwarded) signal(sig, SIG_DFL);  // the parent's forwarding is not ours
  const int null = open("/dev/null", O_RDWR);
  dup2(null, STDIN_FILENO);
  dup2(null, STDOUT_FILENO);
  if (!stderrFile.empty()) {
    const int err = openLockedLog(stderrFile);
    if (err >= 0) dup2(err, STDERR_FILENO), close(err);
  }
  if (null > STDERR_FILENO) close(null);
  close_range(STDERR_FILENO + 1, ~0U, 0);  // no descriptor of the parent (locks) stays open
  int rc = 1;
  try {
    rc = body();
  } catch (const std::exception& e) {
    std::cerr << "pfslam: error: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "pfslam: error: unknown exception\n";
  }
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  _exit(rc);
}

bool singleThreaded() {
  std::error_code ec;
  std::size_t threads = 0;
  for (auto it = std::filesystem::directory_iterator("/proc/self/task", ec);
       !ec && it != std::filesystem::directory_iterator(); it.increment(ec))
    ++threads;
  return !ec && threads == 1;
}

int waitChild(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

pid_t waitAnyChild(ProcessResult& result) {
  int status = 0;
  rusage usage{};
  pid_t pid;
  do {
    pid = wait4(-1, &status, 0, &usage);
  } while (pid < 0 && errno == EINTR);
  if (pid < 0) return -1;
  result.exitStatus = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  result.cpuSeconds = usage.ru_utime.tv_sec + usage.ru_utime.tv_usec * 1e-6 +
                      usage.ru_stime.tv_sec + usage.ru_stime.tv_usec * 1e-6;
  result.peakRssKiB = usage.ru_maxrss;  // Linux: KiB
  return pid;
}

std::string fileTail(const std::filesystem::path& file, std::size_t maxBytes) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return "";
  const std::streamoff size = in.tellg();
  const std::streamoff start =
      size > std::streamoff(maxBytes) ? size - std::streamoff(maxBytes) : 0;
  in.seekg(start);
  std::string text(static_cast<std::size_t>(size - start), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  return text;
}

}  // namespace pfslam::sweep
