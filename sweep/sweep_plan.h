#pragma once
// The runs of a sweep: the spec expanded (datasets × engines × grid axes × sampled points
// × seeds, in that nesting order) into runs with stable ids, the `pfslam run` command of
// each, and the sweep folder's layout (DESIGN.md, Sweeps):
//   DIR/sweep.json          the spec as given
//   DIR/plan.json           the expanded runs and varied keys (collect, status and the
//                           workbench read it; no dataset or preset needs to be found)
//   DIR/runs/<id>/          one run's `pfslam run --out` folder; report.json marks it done
//   DIR/runs/<id>/process.json   exit status, CPU time and peak RSS of the run's process
//   DIR/failed/<id>.json    a failed run: exit status and the tail of its stderr
//   DIR/logs/<id>.stderr    the run's stderr while it runs
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/sweep_spec.h"

namespace pfslam::sweep {

struct SweepRun {
  std::string id;  // 16 hex digits: FNV-1a 64 of the canonical JSON of what defines the run
  std::string dataset, source, preset, engine;
  nlohmann::json options = nlohmann::json::object();  // every --set (fixed and varied)
  nlohmann::json varied = nlohmann::json::object();   // the varied keys only
  std::uint64_t seed = 1;
  nlohmann::json identity() const;  // what the id hashes
};

// Expands the spec; validates every run's complete option document (ConfigError naming
// the run's varied values). Ids are unique (identical runs are merged).
std::vector<SweepRun> expandSweep(const SweepSpec& spec);

// FNV-1a 64-bit hash of `text` as 16 lower-case hex digits.
std::string fnv1a64Hex(const std::string& text);

// The `pfslam run` arguments of a run (without the executable), writing into `runDir`.
std::vector<std::string> runArguments(const SweepRun& run, const SweepSpec& spec,
                                      const std::filesystem::path& runDir);

// Runs of shard `index` of `count` (index i takes runs i, i + count, …).
std::vector<SweepRun> shardOf(const std::vector<SweepRun>& runs, std::size_t index,
                              std::size_t count);

// The sweep folder's paths.
struct SweepLayout {
  std::filesystem::path root;
  std::filesystem::path spec() const { return root / "sweep.json"; }
  std::filesystem::path plan() const { return root / "plan.json"; }
  std::filesystem::path runDir(const std::string& id) const { return root / "runs" / id; }
  std::filesystem::path report(const std::string& id) const { return runDir(id) / "report.json"; }
  std::filesystem::path process(const std::string& id) const { return runDir(id) / "process.json"; }
  std::filesystem::path failure(const std::string& id) const {
    return root / "failed" / (id + ".json");
  }
  std::filesystem::path stderrLog(const std::string& id) const {
    return root / "logs" / (id + ".stderr");
  }
  bool done(const std::string& id) const;  // report.json exists
};

struct SweepPlan {
  std::vector<std::string> variedKeys;
  std::vector<SweepRun> runs;
};

// Writes DIR/sweep.json and DIR/plan.json atomically (every shard writes the same).
void writePlan(const SweepLayout& layout, const SweepSpec& spec, const std::vector<SweepRun>& runs);
// Reads DIR/plan.json; throws ConfigError naming the file when it is absent or invalid.
SweepPlan readPlan(const SweepLayout& layout);

}  // namespace pfslam::sweep
