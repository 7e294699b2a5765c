#include "sweep/slurm_backend.h"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "sweep/run_process.h"
#include "sweep/sweep_workers.h"

namespace pfslam::sweep {
namespace {

// Single-quotes a word for the shell.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct JobRecord {
  std::string id;
  std::size_t tasks = 0;  // 0: not recorded (a folder of an older pfslam)
};

std::vector<JobRecord> readJobs(const SweepLayout& layout) {
  std::vector<JobRecord> jobs;
  std::ifstream in(layout.root / "slurm_jobs.txt");
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    JobRecord job;
    if (words >> job.id) {
      words >> job.tasks;
      jobs.push_back(job);
    }
  }
  return jobs;
}

// The live array tasks of `job` (squeue -r: one line per task, "%K %T": array index, state).
std::vector<ArrayTask> liveTasks(const JobRecord& job, std::size_t runs, std::string& text) {
  std::vector<ArrayTask> tasks;
  std::string out;
  if (runCommandCapture("squeue -h -r -j " + quoted(job.id) + " -o '%K %T'", out) != 0) {
    text += "squeue job " + job.id + ": " + out;
    return tasks;
  }
  const std::size_t count = job.tasks ? job.tasks : std::min<std::size_t>(runs, 1000);
  std::istringstream lines(out);
  for (std::string index, state; lines >> index >> state;) {
    char* end = nullptr;
    const unsigned long i = std::strtoul(index.c_str(), &end, 10);
    if (end == index.c_str() || *end != '\0' || i >= count) continue;  // "N/A", ranges
    tasks.push_back({job.id, i, count, state});
  }
  return tasks;
}

}  // namespace

int runCommandCapture(const std::string& command, std::string& output) {
  output.clear();
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) output.append(buf, n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::size_t arrayTasks(const SlurmOptions& o, std::size_t runs) {
  const std::size_t want = o.tasks ? o.tasks : std::min<std::size_t>(runs, 1000);
  return std::max<std::size_t>(1, std::min(want, std::max<std::size_t>(runs, 1)));
}

std::string sbatchScript(const std::filesystem::path& pfslam, const std::filesystem::path& spec,
                         const SweepLayout& layout, std::size_t runs, const SlurmOptions& o) {
  const auto root = std::filesystem::absolute(layout.root).lexically_normal();
  const std::size_t tasks = arrayTasks(o, runs);
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# pfslam sweep, Slurm backend: array task i runs shard i/" << tasks << " of " << runs
    << " runs;\n# runs whose report.json exists are skipped, so re-submitting resumes.\n"
    << "#SBATCH --job-name=pfslam-sweep\n"
    << "#SBATCH --array=0-" << tasks - 1;
  if (o.maxParallel) s << '%' << o.maxParallel;
  s << "\n#SBATCH --output=" << (root / "slurm" / "%A_%a.out").string() << '\n'
    << "#SBATCH --cpus-per-task=" << o.cpusPerTask << '\n';
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << '\n';
  if (!o.time.empty()) s << "#SBATCH --time=" << o.time << '\n';
  if (!o.mem.empty()) s << "#SBATCH --mem=" << o.mem << '\n';
  for (const auto& line : o.extraLines) s << "#SBATCH " << line << '\n';
  s << "set -euo pipefail\n"
    << "exec " << quoted(std::filesystem::absolute(pfslam).string()) << " sweep "
    << quoted(std::filesystem::absolute(spec).lexically_normal().string()) << " --out "
    << quoted(root.string()) << " --jobs 1 --shard \"$SLURM_ARRAY_TASK_ID/" << tasks << "\""
    << (o.keepTrajectories ? " --keep-trajectories" : "") << '\n';
  return s.str();
}

std::string submitSweep(const std::filesystem::path& script, const SweepLayout& layout,
                        std::size_t tasks) {
  std::filesystem::create_directories(layout.root / "slurm");
  std::string out;
  const int rc = runCommandCapture("sbatch --parsable " + quoted(script.string()), out);
  if (rc != 0)
    throw Error("sbatch " + script.string() + " failed (status " + std::to_string(rc) +
                "): " + out);
  std::string id = out.substr(0, out.find_first_of(";\n"));
  const auto jobs = layout.root / "slurm_jobs.txt";
  std::ofstream(jobs, std::ios::app) << id << ' ' << tasks << '\n';
  return id;
}

SweepStatus classifyRuns(const SweepLayout& layout, const std::vector<SweepRun>& runs,
                         const std::vector<ArrayTask>& tasks) {
  enum class State { Done, Failed, Running, Pending, Open };
  SweepStatus st;
  st.total = runs.size();
  std::vector<State> state(runs.size(), State::Open);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (layout.done(runs[i].id)) {
      state[i] = State::Done;
    } else if (std::filesystem::exists(layout.failure(runs[i].id))) {
      state[i] = State::Failed;
    } else if (runLogLocked(layout.stderrLog(runs[i].id))) {
      state[i] = State::Running;
    }
  }
  for (const auto& task : tasks) {
    const bool running = task.state == "RUNNING" || task.state == "COMPLETING";
    const bool pending = task.state == "PENDING" || task.state == "CONFIGURING" ||
                         task.state == "REQUEUED" || task.state == "SUSPENDED";
    st.tasksRunning += running;
    st.tasksPending += pending;
    if (!running && !pending) continue;
    // The task's shard: runs index, index + count, ... (shardOf), in the order it runs them.
    bool onOne = false;
    for (std::size_t i = task.index; i < runs.size(); i += task.count)
      onOne |= state[i] == State::Running;
    for (std::size_t i = task.index; i < runs.size(); i += task.count) {
      if (state[i] != State::Open) continue;
      state[i] = running && !onOne ? State::Running : State::Pending;
      onOne |= running;
    }
  }
  // Runs still queued in a live worker process (sweep_workers.h): local or any shard.
  const std::set<std::string> queued = runsOfLiveWorkers(layout);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (state[i] == State::Open && queued.contains(runs[i].id)) state[i] = State::Pending;
  }
  for (const State s : state) {
    st.done += s == State::Done;
    st.failed += s == State::Failed;
    st.running += s == State::Running;
    st.pending += s == State::Pending;
    st.interrupted += s == State::Open;
  }
  return st;
}

SweepStatus sweepStatus(const SweepLayout& layout, const std::vector<SweepRun>& runs) {
  std::string text;
  std::vector<ArrayTask> tasks;
  const auto jobs = readJobs(layout);
  for (const auto& job : jobs) {
    const auto live = liveTasks(job, runs.size(), text);
    tasks.insert(tasks.end(), live.begin(), live.end());
    std::string out;
    if (runCommandCapture("sacct -n -P -X -j " + quoted(job.id) + " -o JobID,State,ExitCode",
                          out) == 0) {
      text += "sacct job " + job.id + ":\n" + out;
    } else {
      text += "sacct job " + job.id + ": " + out;
    }
  }
  SweepStatus st = classifyRuns(layout, runs, tasks);
  for (const auto& job : jobs) st.jobIds.push_back(job.id);
  st.schedulerText = std::move(text);
  return st;
}

}  // namespace pfslam::sweep
