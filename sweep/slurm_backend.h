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

// Writes DIR/sweep.sbatch, submits it (sbatch --parsable), appends the job id to
// DIR/slurm_jobs.txt and returns it. Throws Error with sbatch's output on failure.
std::string submitSweep(const std::filesystem::path& script, const SweepLayout& layout);

struct SweepStatus {
  std::size_t total = 0, done = 0, failed = 0, running = 0, pending = 0;
  std::vector<std::string> jobIds;
  std::string schedulerText;  // squeue/sacct lines, or why they could not be asked
};

// Counts from the folder (done = report.json, failed = failed/<id>.json) and, for the
// job ids in DIR/slurm_jobs.txt, squeue's running/pending array tasks.
SweepStatus sweepStatus(const SweepLayout& layout, const std::vector<SweepRun>& runs);

// Runs a shell command; returns its exit status and stdout+stderr.
int runCommandCapture(const std::string& command, std::string& output);

}  // namespace pfslam::sweep
