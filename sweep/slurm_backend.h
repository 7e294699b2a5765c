#pragma once
// The Slurm backend (DESIGN.md, Sweeps): a job array whose task i runs shard i of the
// same run list (`pfslam sweep SPEC --out DIR --shard i/N`), so the sweep folder on a
// shared file system is the only shared state, and a re-submission skips finished runs.
// Status combines the folder's reports with squeue (and sacct where accounting is on).
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/sweep_plan.h"

namespace pfslam::sweep {

struct SlurmOptions {
  std::string partition, time, mem;  // #SBATCH --partition/--time/--mem (empty: site default)
  int cpusPerTask = 1;
  std::size_t tasks = 0;                // array size; 0 = one task per run (at most 1000)
  std::size_t maxParallel = 0;          // the array's %M throttle; 0 = none
  std::vector<std::string> extraLines;  // added as "#SBATCH <line>"
  bool keepTrajectories = false;
};

// The array size actually used for `runs` runs.
std::size_t arrayTasks(const SlurmOptions& o, std::size_t runs);

// The sbatch script. Paths are made absolute; task output goes to DIR/slurm/%A_%a.out.
std::string sbatchScript(const std::filesystem::path& pfslam, const std::filesystem::path& spec,
                         const SweepLayout& layout, std::size_t runs, const SlurmOptions& o);

// Submits DIR/sweep.sbatch (`sbatch --parsable`), appends "JOBID TASKS" to
// DIR/slurm_jobs.txt (status maps a job's array tasks to shards with it) and returns the
// job id. Throws Error with sbatch's output on failure.
std::string submitSweep(const std::filesystem::path& script, const SweepLayout& layout,
                        std::size_t tasks);

// A live array task (squeue): task `index` of a job of `count` tasks runs shard
// index/count; state is squeue's (RUNNING, PENDING, ...).
struct ArrayTask {
  std::string job;
  std::size_t index = 0, count = 1;
  std::string state;
};

// Where each run of a sweep stands. done: report.json; failed: failed/<id>.json;
// running: a live process holds its log's lock, or it is the run a RUNNING array task is
// on (its shard's first unfinished run: a task runs its shard in order, one at a time);
// pending: queued, in the shard of a live task or the list of a live worker process
// (sweep_workers.h); interrupted: none of these (its process or task ended without a
// result: run the sweep again, or re-submit, to finish it).
struct SweepStatus {
  std::size_t total = 0, done = 0, failed = 0, running = 0, pending = 0, interrupted = 0;
  std::size_t tasksRunning = 0, tasksPending = 0;  // live array tasks
  std::vector<std::string> jobIds;
  std::string schedulerText;  // sacct lines, or why squeue/sacct could not be asked
};

// The counts of `runs` from the folder and the live `tasks` (no scheduler asked).
SweepStatus classifyRuns(const SweepLayout& layout, const std::vector<SweepRun>& runs,
                         const std::vector<ArrayTask>& tasks);

// classifyRuns with the live tasks of the jobs in DIR/slurm_jobs.txt from squeue, and
// sacct's account of those jobs (where accounting is on) as text.
SweepStatus sweepStatus(const SweepLayout& layout, const std::vector<SweepRun>& runs);

// Runs a shell command; returns its exit status and stdout+stderr.
int runCommandCapture(const std::string& command, std::string& output);

}  // namespace pfslam::sweep
