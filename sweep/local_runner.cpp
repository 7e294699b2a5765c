#include "sweep/local_runner.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "common/atomic_file.h"
#include "common/error.h"
#include "sweep/run_process.h"
#include "sweep/sweep_workers.h"

namespace pfslam::sweep {
namespace {

struct Running {
  const SweepRun* run;
  std::chrono::steady_clock::time_point started;
};

// Keeps report.json and process.json only (a trajectory-free sweep folder stays small).
void pruneRunFolder(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const auto name = entry.path().filename().string();
    if (name != "report.json" && name != "process.json")
      std::filesystem::remove_all(entry.path(), ec);
  }
}

nlohmann::json processJson(const ProcessResult& r) {
  return {{"exitStatus", r.exitStatus},
          {"signal", r.signal},
          {"cpuSeconds", r.cpuSeconds},
          {"wallSeconds", r.wallSeconds},
          {"peakRssKiB", r.peakRssKiB}};
}

// Records the outcome of one finished process; returns whether the run succeeded.
bool recordOutcome(const SweepRun& run, const SweepLayout& layout, const ProcessResult& r,
                   bool keepTrajectories) {
  std::error_code ec;
  const bool reported = layout.done(run.id);
  if (r.ok() && reported) {
    if (!keepTrajectories) pruneRunFolder(layout.runDir(run.id));
    writeFileAtomically(layout.process(run.id), processJson(r).dump(2) + "\n");
    std::filesystem::remove(layout.failure(run.id), ec);
    std::filesystem::remove(layout.stderrLog(run.id), ec);
    return true;
  }
  nlohmann::json failure = processJson(r);
  failure["id"] = run.id;
  failure["stderrTail"] = fileTail(layout.stderrLog(run.id), 2000);
  if (r.ok()) failure["stderrTail"] = "exited 0 without writing report.json";
  writeFileAtomically(layout.failure(run.id), failure.dump(2) + "\n");
  return false;
}

void recordSpawnFailure(const SweepRun& run, const SweepLayout& layout, const std::string& why) {
  const nlohmann::json failure = {
      {"id", run.id}, {"exitStatus", -1}, {"signal", 0}, {"stderrTail", why}};
  writeFileAtomically(layout.failure(run.id), failure.dump(2) + "\n");
}

pid_t startRun(const SweepRun& run, const SweepSpec& spec, const SweepLayout& layout,
               const LocalRunOptions& options) {
  auto args = runArguments(run, spec, layout.runDir(run.id));
  if (options.inProcess && singleThreaded()) {
    return forkProcess(layout.stderrLog(run.id), [&] { return options.inProcess(args); });
  }
  return spawnProcess(options.pfslam, args, layout.stderrLog(run.id));
}

std::string duration(double s) {
  char buf[32];
  const long t = std::lround(s);
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  } else if (t >= 60) {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lds", t);
  }
  return buf;
}

}  // namespace

double SweepProgress::etaSeconds() const {
  const std::size_t finished = done + failed;
  if (finished == 0) return -1.0;
  const std::size_t left = total - skipped - finished;
  return elapsedSeconds / double(finished) * double(left);
}

std::string progressLine(const SweepProgress& p) {
  const std::size_t complete = p.skipped + p.done + p.failed;
  const int width = 30;
  const int filled = p.total ? static_cast<int>(width * complete / p.total) : width;
  std::string line(1, '[');
  line.append(std::size_t(filled), '#').append(std::size_t(width - filled), '.').append("] ");
  line += std::to_string(p.skipped + p.done) + "/" + std::to_string(p.total) + " done";
  if (p.skipped) line += " (" + std::to_string(p.skipped) + " before)";
  line += ", " + std::to_string(p.failed) + " failed, " + std::to_string(p.running) + " running";
  const double eta = p.etaSeconds();
  line += eta < 0.0 ? ", ETA --" : ", ETA " + duration(eta);
  return line;
}

SweepProgress runLocally(const std::vector<SweepRun>& runs, const SweepSpec& spec,
                         const SweepLayout& layout, const LocalRunOptions& options,
                         const std::function<void(const SweepProgress&)>& progress) {
  for (const char* sub : {"runs", "failed", "logs"})
    std::filesystem::create_directories(layout.root / sub);
  const auto t0 = std::chrono::steady_clock::now();
  SweepProgress p;
  p.total = runs.size();
  std::vector<const SweepRun*> todo;
  for (const auto& r : runs) {
    // Done, or running in another live process (its log is locked): not started here.
    if (layout.done(r.id) || runLogLocked(layout.stderrLog(r.id))) {
      ++p.skipped;
    } else {
      todo.push_back(&r);
    }
  }
  const WorkerRecord worker(layout, todo);  // `sweep status` sees this process's queue
  const SignalForwarding forwarding;
  const auto notify = [&] {
    p.elapsedSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (progress) progress(p);
  };
  notify();
  std::map<pid_t, Running> active;
  std::size_t next = 0;
  const std::size_t jobs = std::max<std::size_t>(1, options.jobs);
  while (next < todo.size() || !active.empty()) {
    while (next < todo.size() && active.size() < jobs) {
      const SweepRun& run = *todo[next++];
      std::error_code ec;
      std::filesystem::remove_all(layout.runDir(run.id), ec);  // a partial folder of a killed run
      pid_t pid = -1;
      try {
        pid = startRun(run, spec, layout, options);
      } catch (const Error& e) {  // e.g. the executable replaced mid-sweep: this run fails
        recordSpawnFailure(run, layout, e.what());
        ++p.failed;
        notify();
        continue;
      }
      active[pid] = {&run, std::chrono::steady_clock::now()};
      trackChild(pid);
      p.running = active.size();
      notify();
    }
    if (active.empty()) continue;  // every remaining run failed to start
    ProcessResult result;
    const pid_t pid = waitAnyChild(result);
    if (pid < 0) throw Error("sweep: lost track of the run processes");
    const auto it = active.find(pid);
    if (it == active.end()) continue;  // not one of ours
    result.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.started)
            .count();
    if (recordOutcome(*it->second.run, layout, result, options.keepTrajectories)) {
      ++p.done;
    } else {
      ++p.failed;
    }
    untrackChild(pid);
    active.erase(it);
    p.running = active.size();
    notify();
  }
  return p;
}

}  // namespace pfslam::sweep
