// `pfslam run DATASET`: runs the particle filter and/or dead reckoning over a dataset and
// writes map.pgm + map.yaml (ROS map_server), trajectory_<engine>.tum (one pose per
// scan), texture.png (when the dataset has images) and report.json, all atomically,
// into --out. The folder as a whole is crash-consistent (common/run_folder.h): it is
// staged and moved into place, report.json marks a complete run, a complete run is not
// overwritten without --force, and --out is checked writable before the run. Before any
// engine allocates, the run's memory is estimated (slam/memory_estimate.h) and refused
// beyond --max-memory (default: half of physical memory).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli/commands.h"
#include "cli/run_figures_option.h"
#include "common/error.h"
#include "common/run_folder.h"
#include "datasets/open_dataset.h"
#include "export/map_writer.h"
#include "export/report_writer.h"
#include "export/tum_writer.h"
#include "io/laser_usability.h"
#include "slam/engine_factory.h"
#include "slam/memory_estimate.h"
#include "slam/preset_migration.h"
#include "slam/run_report.h"
#include "slam/run_session.h"
#include "slam/slam_options.h"
#include "texture/texture_export.h"

namespace pfslam::cli {
namespace {

struct RunArgs {
  std::string dataset;
  std::string preset;  // empty: the dataset family's preset
  std::vector<std::string> overrides;
  std::optional<std::size_t> particles;
  std::optional<std::uint64_t> seed;
  std::string engine = "all";
  std::string out = "pfslam-run";
  std::optional<double> start, end;
  std::string relations;  // empty: <dataset stem>.relations beside the dataset, if any
  bool quiet = false;
  bool figures = false;   // also write the run figures (run_figures_option.h)
  bool force = false;     // replace a complete run in --out
  std::string maxMemory;  // "8G"; empty: half of physical memory
};

// A progress bar on stderr, redrawn at most every 0.1 s, only when stderr is a terminal.
class ProgressBar {
 public:
  ProgressBar(bool enabled) : enabled_(enabled) {}
  bool operator()(std::size_t done, std::size_t total) {
    if (!enabled_ || total == 0) return true;
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return true;
    last_ = now;
    const int width = 40, filled = static_cast<int>(width * done / total);
    std::fprintf(stderr, "\r[%s%s] %3d%% %zu/%zu events", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), static_cast<int>(100 * done / total),
                 done, total);
    if (done == total) std::fputc('\n', stderr);
    return true;
  }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point last_{};
};

// The preset, its renamed keys migrated (one warning each on stderr), then --particles,
// --seed and --set applied; errors name the preset file or the assignment.
SlamOptions resolveOptions(const RunArgs& a, const Dataset& d,
                           const std::vector<std::string>& engines, std::string& presetName) {
  presetName = a.preset.empty() ? presetForFormat(d.format) : a.preset;
  const auto file = findPreset(presetName);
  nlohmann::json doc = readPresetDocument(file);
  try {
    for (const auto& w : migratePresetDocument(doc))
      std::cerr << "pfslam: warning: " << file.string() << ": " << w << '\n';
    (void)parseSlamOptions(doc);  // the preset alone: its errors name the file
  } catch (const ConfigError& e) {
    throw ConfigError(file.string() + ": " + e.what());
  }
  std::vector<std::string> assignments = a.overrides;
  for (const auto& engine : engines) {  // one key per engine run that has particles
    const std::string key = engineParticlesKey(engine);
    if (a.particles && !key.empty())
      assignments.push_back(key + "=" + std::to_string(*a.particles));
  }
  if (a.seed) assignments.push_back("seed=" + std::to_string(*a.seed));
  for (const auto& assignment : assignments) applyOverride(doc, assignment);
  try {
    return parseSlamOptions(doc);
  } catch (const ConfigError& e) {
    // An error the overrides brought in names the assignment that caused it.
    const std::string what = e.what();
    for (const auto& assignment : assignments) {
      const std::string key = assignment.substr(0, assignment.find('='));
      if (what.starts_with(key + ":")) throw ConfigError("--set " + assignment + ": " + what);
    }
    throw ConfigError("--set: " + what);
  }
}

// "all" → every engine; otherwise a comma-separated list of engine names ("pf,rbpf"), in
// that order, without duplicates. Throws ConfigError naming a bad entry.
std::vector<std::string> engineList(const std::string& text) {
  if (text == "all") return engineNames();
  const auto known = engineNames();
  std::vector<std::string> names;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string name = text.substr(begin, comma - begin);
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const auto& k : known) list += k + ", ";
      throw ConfigError("--engine " + text + ": unknown engine \"" + name + "\" (expected " + list +
                        "a comma-separated list of them, or all)");
    }
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    begin = comma + 1;
  }
  return names;
}

// <folder>/<stem>.relations beside a CARMEN log such as intel.clf.bz2, if it exists.
std::filesystem::path defaultRelations(const std::string& source) {
  std::filesystem::path p(source);
  std::string stem = p.filename().string();
  stem = stem.substr(0, stem.find('.'));
  const auto candidate = p.parent_path() / (stem + ".relations");
  return std::filesystem::is_regular_file(candidate) ? candidate : std::filesystem::path();
}

void writeOutputs(RunSession& session, const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  for (std::size_t i = 0; i < session.engineCount(); ++i) {
    const SnapshotPtr snap = session.engine(i).snapshot();
    writeTumTrajectory(out / ("trajectory_" + snap->engine + ".tum"), snap->trajectory);
    // map.pgm is the first engine's (the particle filter's when it runs); others get a suffix.
    const std::string base = i == 0 ? "map" : "map_" + snap->engine;
    if (snap->grid) writeMap(out / (base + ".pgm"), out / (base + ".yaml"), *snap->grid);
    // texture.png (same grid lattice, map.pgm orientation) when the dataset has images.
    if (snap->texture && !snap->texture->colour.empty()) {
      const std::string name = i == 0 ? "texture.png" : "texture_" + snap->engine + ".png";
      writeTexturePng(out / name, *snap->texture);
    }
  }
}

void printSummary(const nlohmann::json& report) {
  for (const auto& e : report["engines"]) {
    std::cout << e["engine"].get<std::string>() << ": " << e["scanUpdates"] << " scans, "
              << e["resamples"] << " resamples, " << e["wallSeconds"].get<double>() << " s";
    if (e["scores"].contains("relations")) {
      const auto& r = e["scores"]["relations"];
      std::cout << ", relations " << r["translationM"]["mean"].get<double>() << " ± "
                << r["translationM"]["std"].get<double>() << " m, "
                << r["rotationDeg"]["mean"].get<double>() << " ± "
                << r["rotationDeg"]["std"].get<double>() << " deg (" << r["scored"] << " scored)";
    }
    if (e["scores"].contains("groundTruth")) {
      std::cout << ", ATE " << e["scores"]["groundTruth"]["ate"]["rmse"].get<double>() << " m";
    }
    if (e.contains("adaptivePrior")) {
      const auto& a = e["adaptivePrior"];
      std::cout << ", odometry prior scale " << a["scaleMean"].get<double>() << " mean (above 1 at "
                << a["updatesGrown"] << " of " << a["updates"] << " updates)";
    }
    std::cout << '\n';
  }
  std::cout << "wall " << report["wallSeconds"].get<double>() << " s, "
            << report["timesRealTime"].get<double>() << "x real time\n";
}

// The engines of `names` that can run on `dataset` (no pf/rbpf without LiDAR), saying
// on stderr (also with --quiet: a warning) which were left out and why; throws
// ConfigError when none is left.
std::vector<std::string> enginesFor(const std::vector<std::string>& names, const Dataset& dataset) {
  std::vector<std::string> skipped;
  std::vector<std::string> runnable = runnableEngines(names, dataset, skipped);
  std::string list;
  for (const auto& s : skipped) {
    std::cerr << "pfslam run: " << s << " (skipped)\n";
    list += (list.empty() ? "" : "; ") + s;
  }
  if (runnable.empty())
    throw ConfigError(dataset.sourcePath + ": no engine can run (" + list + ")");
  return runnable;
}

// Refuses (ResourceError) a run whose estimate exceeds the limit, naming the option that
// drives it; prints the estimate unless quiet.
void checkMemory(const RunArgs& a, const SlamOptions& options,
                 const std::vector<std::string>& engines, const Dataset& dataset) {
  const double limit =
      a.maxMemory.empty() ? defaultMemoryLimit() : parseByteSize(a.maxMemory, "--max-memory");
  const MemoryEstimate estimate = estimateRunMemory(options, engines, dataset);
  const double total = estimate.totalBytes();
  if (limit > 0.0 && total > limit) {
    const MemoryItem& big = estimate.driving();
    throw ResourceError("the run would need about " + formatBytes(total) +
                        " of memory, more than " + "--max-memory " + formatBytes(limit) +
                        (a.maxMemory.empty() ? " (half of "
                                               "physical memory)"
                                             : "") +
                        "; most of it is the " + big.what + ", " + formatBytes(big.bytes) +
                        ", driven by " + big.option + " (change it, or raise --max-memory)");
  }
}

// Phase names for a std::bad_alloc that escapes despite the estimate.
struct Phase {
  const char* what = "parsing the arguments";
};

// --start: finite seconds >= 0; --end: seconds >= 0 (inf: the end), after the start.
// Checked before loading; a window past the data is refused by the loaders.
void checkTimeWindow(const RunArgs& a) {
  const auto check = [](const char* flag, const std::optional<double>& t, bool infOk) {
    if (t && !(*t >= 0.0 && (std::isfinite(*t) || infOk))) {
      std::ostringstream msg;
      msg << flag << ' ' << *t << ": expected a finite number of seconds >= 0 from the first "
          << "time stamp";
      throw ConfigError(msg.str());
    }
  };
  check("--start", a.start, false);
  check("--end", a.end, true);
  if (a.start && a.end && !(*a.start < *a.end)) {
    std::ostringstream msg;
    msg << "--start " << *a.start << " --end " << *a.end << ": expected start < end";
    throw ConfigError(msg.str());
  }
}

int runCommand(const RunArgs& a, Phase& phase) {
  checkTimeWindow(a);
  const std::vector<std::string> engineNamesToRun = engineList(a.engine);  // before loading
  RunFolder folder(a.out, a.force);  // before loading: --out must be usable
  const std::filesystem::path out = folder.staging();
  phase.what = "loading the dataset";
  LoadOptions load;
  if (a.start) load.timeBegin = *a.start;
  if (a.end) load.timeEnd = *a.end;
  auto dataset = std::make_shared<Dataset>(openDataset(a.dataset, load));
  checkLaserUsable(*dataset);  // a laser the engines cannot use: refused with the count
  std::string presetName;
  const SlamOptions options = resolveOptions(a, *dataset, engineNamesToRun, presetName);
  const std::vector<std::string> runnable = enginesFor(engineNamesToRun, *dataset);
  checkMemory(a, options, runnable, *dataset);
  phase.what = "creating the engines";
  std::vector<std::unique_ptr<SlamEngine>> engines;
  for (const auto& name : runnable) engines.push_back(makeEngine(name, options));
  std::vector<Relation> relations;
  const std::filesystem::path relationsFile = a.relations.empty()
                                                  ? defaultRelations(dataset->sourcePath)
                                                  : std::filesystem::path(a.relations);
  if (!relationsFile.empty()) relations = readRelations(relationsFile);
  RunFiguresOption figures(a.figures);
  figures.wrap(engines);
  RunSession session(dataset, std::move(engines));
  ProgressBar bar(!a.quiet && isatty(STDERR_FILENO));
  phase.what = "running the engines";
  session.run([&](std::size_t done, std::size_t total) { return bar(done, total); });
  phase.what = "writing the results";
  writeOutputs(session, out);
  figures.write(session, out);
  nlohmann::json report =
      buildRunReport(session, options, presetName, relationsFile.empty() ? nullptr : &relations);
  if (!relationsFile.empty()) report["relationsFile"] = relationsFile.string();
  writeJsonReport(out / RunFolder::kMarker, report);  // the completion marker, last
  folder.commit();
  if (!a.quiet) printSummary(report);
  return 0;
}

}  // namespace

void registerRunCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run =
      app.add_subcommand("run", "Run SLAM over a dataset and export map, trajectories and report");
  run->add_option("dataset", args->dataset, "Dataset file/folder, or \"demo\"")->required();
  run->add_option("--preset", args->preset,
                  "Preset name or JSON file (default: the dataset family's)");
  run->add_option("--set", args->overrides,
                  "Override an option: key.path=value (repeatable; `pfslam options` lists "
                  "every key with its type, range and default)");
  run->add_option("--particles", args->particles,
                  "Number of particles of the engines run: pf's filter.particles, rbpf's "
                  "rbpf.filter.particles");
  run->add_option("--seed", args->seed, "Random seed");
  run->add_option("--engine", args->engine,
                  "Engines to run: pf, dr, rbpf, a comma-separated list of them (pf,rbpf), "
                  "or all")
      ->capture_default_str();
  run->add_option("--out", args->out, "Output folder")->capture_default_str();
  run->add_option("--start", args->start,
                  "Start time, seconds from the dataset's first time stamp");
  run->add_option("--end", args->end, "End time, seconds from the dataset's first time stamp");
  run->add_option("--relations", args->relations,
                  "Relations file to score against (default: beside the log)");
  run->add_flag("--quiet", args->quiet, "No progress bar and no summary");
  run->add_flag("--figures", args->figures,
                "Also write map/comparison/neff/timing figures (PNG; map also SVG, PDF)");
  run->add_flag("--force", args->force, "Replace a complete run already in --out");
  run->add_option("--max-memory", args->maxMemory,
                  "Refuse runs estimated to need more memory (e.g. 8G, 512M; default: half "
                  "of physical memory)");
  run->callback([args, &exitCode] {
    Phase phase;
    try {
      exitCode = runCommand(*args, phase);
    } catch (const std::bad_alloc&) {
      throw ResourceError(std::string("out of memory while ") + phase.what +
                          " (the memory estimate did not foresee it; lower the particle count "
                          "or coarsen mapping.resolution)");
    }
  });
}

}  // namespace pfslam::cli
