// `pfslam sweep SPEC --out DIR`: runs a parameter sweep locally (a pool of worker
// processes) or as a Slurm job array; `pfslam sweep status DIR` and `pfslam sweep collect
// DIR` read the folder. Thin over the pfslam_sweep library (sweep/*.h).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include <tbb/cache_aligned_allocator.h>
#include <tbb/global_control.h>
#include <opencv2/imgcodecs.hpp>

#include "cli/cli_app.h"
#include "cli/commands.h"
#include "common/atomic_file.h"
#include "common/error.h"
#include "sweep/dataset_caches.h"
#include "sweep/local_runner.h"
#include "sweep/slurm_backend.h"
#include "sweep/sweep_figures.h"
#include "sweep/sweep_results.h"

namespace pfslam::cli {
namespace {

using namespace pfslam::sweep;

struct SweepArgs {
  std::string spec, out, backend = "local", shard;
  std::size_t jobs = 0;  // 0 = the core count
  bool keepTrajectories = false, dryRun = false, quiet = false;
  SlurmOptions slurm;
};

std::filesystem::path selfExecutable() {
  std::error_code ec;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("cannot find the pfslam executable (/proc/self/exe)");
  return exe;
}

// Threads per run: the cores of a Slurm task (SLURM_CPUS_PER_TASK), else the machine's
// cores shared by the `jobs` runs at once, so the pool does not oversubscribe the cores
// (results do not depend on it: particle streams are seeded per particle, DESIGN.md).
std::size_t threadsPerRun(std::size_t jobs) {
  if (const char* slurm = std::getenv("SLURM_CPUS_PER_TASK")) {
    const long n = std::strtol(slurm, nullptr, 10);
    if (n > 0) return static_cast<std::size_t>(n);
  }
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  return std::max<std::size_t>(1, cores / std::max<std::size_t>(1, jobs));
}

// One-time set-up that every run would repeat, done once in the sweep process so its
// forked runs inherit it: TBB loads its allocator and topology libraries (dlopen) on
// first use and OpenCV registers its image codecs (GDAL's among them) on the first
// encode, together ~35 ms of CPU per run (perf). None of it starts a thread (the runner
// checks: with a second thread it starts runs as new programs instead).
void warmUpForForkedRuns() {
  tbb::cache_aligned_allocator<char> allocator;
  allocator.deallocate(allocator.allocate(64), 64);
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              std::max(1u, std::thread::hardware_concurrency()));
  }
  std::vector<uchar> png;
  cv::imencode(".png", cv::Mat(1, 1, CV_8UC1, cv::Scalar(0)), png);
}

// A run in a forked child of the sweep: the `pfslam run` command line, parsed and run as
// the pfslam program would (local_runner.h), on at most `threads` threads.
int runInProcess(const std::vector<std::string>& args, std::size_t threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  std::vector<std::string> words{"pfslam"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  return runCli(static_cast<int>(words.size()), argv.data());
}

void parseShard(const std::string& text, std::size_t& index, std::size_t& count) {
  unsigned long long i = 0, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%llu/%llu%c", &i, &n, &tail) != 2 || n == 0 || i >= n)
    throw ConfigError("--shard " + text + ": expected INDEX/COUNT with INDEX < COUNT");
  index = i;
  count = n;
}

int runSweep(const SweepArgs& a) {
  if (a.spec.empty()) throw ConfigError("pfslam sweep: expected SPEC (or status DIR, collect DIR)");
  if (a.out.empty()) throw ConfigError("pfslam sweep " + a.spec + ": --out DIR is required");
  const SweepSpec spec = loadSweepSpec(a.spec);  // every error before any run
  const std::vector<SweepRun> runs = expandSweep(spec);
  const SweepLayout layout{a.out};
  if (a.backend == "slurm") {
    const std::string script = sbatchScript(selfExecutable(), a.spec, layout, runs.size(), a.slurm);
    if (a.dryRun) {
      std::cout << script;
      return 0;
    }
    writePlan(layout, spec, runs);
    const auto file = layout.root / "sweep.sbatch";
    writeFileAtomically(file, script);
    const std::string id = submitSweep(file, layout, arrayTasks(a.slurm, runs.size()));
    std::cout << "submitted job array " << id << " (" << arrayTasks(a.slurm, runs.size())
              << " tasks, " << runs.size() << " runs) from " << file.string()
              << "; `pfslam sweep status " << a.out << "` to follow\n";
    return 0;
  }
  if (a.backend != "local")
    throw ConfigError("--backend " + a.backend + ": expected local or slurm");
  std::vector<SweepRun> mine = runs;
  if (!a.shard.empty()) {
    std::size_t index = 0, count = 1;
    parseShard(a.shard, index, count);
    mine = shardOf(runs, index, count);
  }
  if (a.dryRun) {
    for (const auto& r : mine)
      std::cout << r.id << ' ' << r.dataset << ' ' << r.engine << ' ' << r.varied.dump() << " seed "
                << r.seed << '\n';
    return 0;
  }
  writePlan(layout, spec, runs);
  mine = withDatasetCaches(mine, layout);  // demo:/sim: worlds built once, then loaded
  const std::size_t jobs = a.jobs ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads = threadsPerRun(jobs);
  warmUpForForkedRuns();
  LocalRunOptions options{
      selfExecutable(), jobs, a.keepTrajectories,
      [threads](const std::vector<std::string>& args) { return runInProcess(args, threads); }};
  const bool tty = !a.quiet && isatty(STDERR_FILENO);
  const SweepProgress p = runLocally(mine, spec, layout, options, [&](const SweepProgress& s) {
    if (tty) std::cerr << '\r' << progressLine(s) << "\033[K" << std::flush;
  });
  if (tty) std::cerr << '\n';
  if (!a.quiet) std::cout << progressLine(p) << " in " << std::lround(p.elapsedSeconds) << " s\n";
  return p.failed ? 1 : 0;
}

int statusCommand(const std::string& dir) {
  const SweepLayout layout{dir};
  const SweepPlan plan = readPlan(layout);
  const SweepStatus st = sweepStatus(layout, plan.runs);
  std::cout << dir << ": " << st.done << '/' << st.total << " runs done, " << st.running
            << " running, " << st.pending << " pending, " << st.failed << " failed, "
            << st.interrupted << " interrupted\n";
  if (st.interrupted)
    std::cout << "  interrupted: started or queued, but no process or array task is on them; "
                 "run the sweep again (or re-submit it) to finish them\n";
  if (!st.jobIds.empty()) {
    std::cout << "  Slurm job";
    for (const auto& id : st.jobIds) std::cout << ' ' << id;
    std::cout << ": " << st.tasksRunning << " array tasks running, " << st.tasksPending
              << " pending\n"
              << st.schedulerText;
  }
  return 0;
}

int collectCommand(const std::string& dir, std::string metric, const std::string& best) {
  const SweepLayout layout{dir};
  const SweepPlan plan = readPlan(layout);
  const auto rows = readResults(plan.runs, layout);
  const auto summary = summarize(rows);
  writeResultsCsv(layout.root / "results.csv", rows, plan.variedKeys);
  writeSummaryCsv(layout.root / "summary.csv", summary, plan.variedKeys);
  if (metric.empty()) metric = defaultMetric(rows);
  const auto figures =
      writeSweepFigures(rows, summary, plan.variedKeys, metric, layout.root / "figures");
  std::size_t ok = 0, failed = 0;
  for (const auto& r : rows) ok += r.status == "ok", failed += r.status == "failed";
  std::cout << "collected " << ok << " finished, " << failed << " failed, "
            << rows.size() - ok - failed << " not finished of " << rows.size()
            << " runs: " << (layout.root / "results.csv").string() << ", summary.csv ("
            << summary.size() << " settings), " << figures.size() << " figures in figures/\n";
  if (!best.empty()) {
    const auto& g = summary[bestGroup(summary, best)];
    const auto file = layout.root / ("best_" + best + ".json");
    writeFileAtomically(file, bestPreset(g, best).dump(2) + "\n");
    std::cout << "best by " << best << ": " << g.engine << " on " << g.dataset << ' '
              << g.varied.dump() << " → " << file.string() << '\n';
  }
  return 0;
}

void addSlurmOptions(CLI::App* sweep, SweepArgs& a) {
  sweep->add_option("--partition", a.slurm.partition, "Slurm: #SBATCH --partition");
  sweep->add_option("--time", a.slurm.time, "Slurm: time limit per array task (#SBATCH --time)");
  sweep->add_option("--mem", a.slurm.mem, "Slurm: memory per array task (#SBATCH --mem, e.g. 2G)");
  sweep->add_option("--cpus-per-task", a.slurm.cpusPerTask, "Slurm: #SBATCH --cpus-per-task")
      ->capture_default_str();
  sweep->add_option("--tasks", a.slurm.tasks,
                    "Slurm: array size (default: one task per run, ≤ 1000)");
  sweep->add_option("--max-parallel", a.slurm.maxParallel, "Slurm: array throttle %M (0: none)");
  sweep->add_option(
      "--sbatch-line", a.slurm.extraLines,
      "Slurm: an extra '#SBATCH ...' line, e.g. --sbatch-line='--account=lab' (repeatable)");
}

}  // namespace

void registerSweepCommand(CLI::App& app, int& exitCode) {
  auto a = std::make_shared<SweepArgs>();
  CLI::App* sweep =
      app.add_subcommand("sweep",
                         "Run a parameter sweep (local worker processes or a Slurm job array); "
                         "`sweep status DIR`, `sweep collect DIR`");
  sweep->add_option("spec", a->spec, "Sweep spec (JSON, resources/sweep.schema.json)");
  sweep->add_option("--out", a->out, "Sweep folder (runs/, plan.json, results)");
  sweep->add_option("--jobs", a->jobs, "Worker processes at once (default: the core count)");
  sweep->add_option("--backend", a->backend, "local or slurm")->capture_default_str();
  sweep->add_option("--shard", a->shard, "Run only shard INDEX/COUNT of the run list");
  sweep->add_flag("--keep-trajectories", a->keepTrajectories,
                  "Keep each run's maps and trajectories");
  sweep->add_flag("--dry-run", a->dryRun,
                  "Print the runs (local) or the sbatch script (slurm); run nothing");
  sweep->add_flag("--quiet", a->quiet, "No progress bar and no summary");
  addSlurmOptions(sweep, *a);
  auto statusDir = std::make_shared<std::string>();
  CLI::App* status = sweep->add_subcommand("status", "Done/running/failed runs of a sweep folder");
  status->add_option("dir", *statusDir, "Sweep folder")->required();
  status->callback([statusDir, &exitCode] { exitCode = statusCommand(*statusDir); });
  auto collectDir = std::make_shared<std::string>(), metric = std::make_shared<std::string>(),
       best = std::make_shared<std::string>();
  CLI::App* collect = sweep->add_subcommand(
      "collect", "results.csv, summary.csv and figures of a sweep folder; --best METRIC: a preset");
  collect->add_option("dir", *collectDir, "Sweep folder")->required();
  collect->add_option("--metric", *metric, "Metric of the figures (default: relations or ATE)");
  collect->add_option("--best", *best, "Write best_METRIC.json: the best setting as a preset");
  collect->callback([=, &exitCode] { exitCode = collectCommand(*collectDir, *metric, *best); });
  sweep->callback([a, status, collect, &exitCode] {
    if (status->parsed() || collect->parsed()) return;
    exitCode = runSweep(*a);
  });
}

}  // namespace pfslam::cli
