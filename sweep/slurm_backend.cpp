#include "sweep/slurm_backend.h"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"

namespace pfslam::sweep {
namespace {

// Single-quotes a word for the shell.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::vector<std::string> readJobIds(const SweepLayout& layout) {
  std::vector<std::string> ids;
  std::ifstream in(layout.root / "slurm_jobs.txt");
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) ids.push_back(line);
  }
  return ids;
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

std::string submitSweep(const std::filesystem::path& script, const SweepLayout& layout) {
  std::filesystem::create_directories(layout.root / "slurm");
  std::string out;
  const int rc = runCommandCapture("sbatch --parsable " + quoted(script.string()), out);
  if (rc != 0)
    throw Error("sbatch " + script.string() + " failed (status " + std::to_string(rc) +
                "): " + out);
  std::string id = out.substr(0, out.find_first_of(";\n"));
  const auto jobs = layout.root / "slurm_jobs.txt";
  std::ofstream(jobs, std::ios::app) << id << '\n';
  return id;
}

SweepStatus sweepStatus(const SweepLayout& layout, const std::vector<SweepRun>& runs) {
  SweepStatus st;
  st.total = runs.size();
  for (const auto& r : runs) {
    if (layout.done(r.id)) {
      ++st.done;
    } else if (std::filesystem::exists(layout.failure(r.id))) {
      ++st.failed;
    }
  }
  st.jobIds = readJobIds(layout);
  for (const auto& id : st.jobIds) {
    std::string out;
    if (runCommandCapture("squeue -h -r -j " + quoted(id) + " -o '%i %T'", out) == 0) {
      std::istringstream lines(out);
      for (std::string task, state; lines >> task >> state;) {
        if (state == "RUNNING" || state == "COMPLETING") ++st.running;
        if (state == "PENDING" || state == "CONFIGURING") ++st.pending;
      }
      st.schedulerText += "squeue job " + id + ":\n" + out;
    } else {
      st.schedulerText += "squeue job " + id + ": " + out;
    }
    if (runCommandCapture("sacct -n -P -X -j " + quoted(id) + " -o JobID,State,ExitCode", out) ==
        0) {
      st.schedulerText += "sacct job " + id + ":\n" + out;
    } else {
      st.schedulerText += "sacct job " + id + ": " + out;
    }
  }
  return st;
}

}  // namespace pfslam::sweep
