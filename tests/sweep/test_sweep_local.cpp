// The local backend end to end with the real `pfslam run` (demo, a few seconds, few
// particles): one process per run, resume skips finished runs, a failing run is recorded
// and the others go on, collect writes the tables, figures and a loadable best preset.
// `pfslam sweep` over demo:1 builds the world once into the folder's dataset cache, forks
// its runs, and gives what `pfslam run demo:1` gives, bit for bit. Status counts runs.
#include <QtTest>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "slam/slam_options.h"
#include "support/temp_dir.h"
#include "sweep/dataset_caches.h"
#include "sweep/local_runner.h"
#include "sweep/run_process.h"
#include "sweep/slurm_backend.h"
#include "sweep/sweep_figures.h"
#include "sweep/sweep_results.h"
#include "sweep/sweep_workers.h"

using namespace pfslam;
using namespace pfslam::sweep;

namespace {

std::filesystem::path pfslamBinary() {
  const char* dir = std::getenv("PFSLAM_BINARY_DIR");
  return std::filesystem::path(dir ? dir : ".") / "app" / "pfslam";
}

// 6 s of the demo robot written once by `pfslam sim` (no RGB-D): loading it costs far
// less than building the in-memory demo in every run process.
const std::filesystem::path& simFolder() {
  static test::TempDir dir;
  static const std::filesystem::path folder = [] {
    const auto out = dir / "sim-1";
    const std::string cmd = "'" + pfslamBinary().string() + "' sim --out '" + out.string() +
                            "' --seed 1 --duration 6 --rgbd-rate 0 --quiet";
    if (std::system(cmd.c_str()) != 0) qFatal("pfslam sim failed");
    return out;
  }();
  return folder;
}

SweepSpec fourRuns() {
  nlohmann::json spec = nlohmann::json::parse(R"({
    "engines": ["pf"], "preset": "demo",
    "axes": [{"key": "filter.particles", "values": [4, 8]}],
    "seeds": [1, 2]})");
  spec["datasets"] = {simFolder().string()};
  return parseSweepSpec(spec, ".");
}

std::vector<std::string> lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string fileBytes(const std::filesystem::path& file) {
  std::stringstream s;
  s << std::ifstream(file, std::ios::binary).rdbuf();
  return s.str();
}

nlohmann::json readJson(const std::filesystem::path& file) {
  return nlohmann::json::parse(std::ifstream(file));
}

std::string commandOutput(const std::string& command) {
  std::string out;
  runCommandCapture(command, out);
  return out;
}

SweepRun fakeRun(int i) {
  SweepRun r;
  r.id = "run";
  r.id += static_cast<char>('0' + i);
  return r;
}

}  // namespace

class TestSweepLocal : public QObject {
  Q_OBJECT
 private slots:
  void runsResumesAndCollects() {
    QVERIFY(std::filesystem::exists(pfslamBinary()));
    test::TempDir dir;
    const SweepSpec spec = fourRuns();
    const auto runs = expandSweep(spec);
    const SweepLayout layout{dir.path()};
    writePlan(layout, spec, runs);
    std::size_t calls = 0, maxRunning = 0;
    const auto p =
        runLocally(runs, spec, layout, {pfslamBinary(), 2, false, {}}, [&](const SweepProgress& s) {
          ++calls;
          maxRunning = std::max(maxRunning, s.running);
        });
    QCOMPARE(p.done, std::size_t(4));
    QCOMPARE(p.failed, std::size_t(0));
    QCOMPARE(maxRunning, std::size_t(2));  // a pool of two worker processes
    QVERIFY(calls >= 9);                   // start + finish of each run, and the first call
    for (const auto& r : runs) {
      QVERIFY(layout.done(r.id));
      QVERIFY(std::filesystem::exists(layout.process(r.id)));
      QVERIFY(!std::filesystem::exists(layout.runDir(r.id) / "trajectory_pf.tum"));  // pruned
    }
    const auto stamp = std::filesystem::last_write_time(layout.report(runs[0].id));
    const auto again = runLocally(runs, spec, layout, {pfslamBinary(), 2, false, {}}, {});
    QCOMPARE(again.skipped, std::size_t(4));
    QCOMPARE(again.done, std::size_t(0));
    QCOMPARE(std::filesystem::last_write_time(layout.report(runs[0].id)), stamp);  // not re-run

    const auto rows = readResults(readPlan(layout).runs, layout);
    const std::size_t ate = metricIndex("ate_rmse_m"), cpu = metricIndex("cpu_s"),
                      neff = metricIndex("neff_mean"), rss = metricIndex("peak_rss_mib");
    for (const auto& r : rows) {
      QCOMPARE(r.status, std::string("ok"));
      QVERIFY(r.metrics[ate] > 0.0 && r.metrics[ate] < 5.0);
      QVERIFY(r.metrics[cpu] > 0.0 && r.metrics[rss] > 1.0);
      QVERIFY(r.metrics[neff] >= 1.0 && r.metrics[neff] <= 8.0);
    }
    const auto summary = summarize(rows);
    QCOMPARE(summary.size(), std::size_t(2));
    QCOMPARE(summary[0].ok, std::size_t(2));
    QCOMPARE(summary[0].mean[ate], (rows[0].metrics[ate] + rows[1].metrics[ate]) / 2.0);
    QCOMPARE(summary[0].worst[ate], std::max(rows[0].metrics[ate], rows[1].metrics[ate]));
    writeResultsCsv(dir / "results.csv", rows, {"filter.particles"});
    writeSummaryCsv(dir / "summary.csv", summary, {"filter.particles"});
    QCOMPARE(lines(dir / "results.csv").size(), std::size_t(5));
    QVERIFY(lines(dir / "results.csv")[0].starts_with(
        "id,dataset,engine,filter.particles,seed,status"));
    QCOMPARE(lines(dir / "summary.csv").size(), std::size_t(3));

    const auto figures =
        writeSweepFigures(rows, summary, {"filter.particles"}, "ate_rmse_m", dir / "figures");
    QCOMPARE(figures.size(), std::size_t(4));  // error vs particles, Pareto; PNG + SVG each
    for (const auto& f : figures) {
      if (f.extension() == ".png") {
        const cv::Mat image = cv::imread(f.string());
        QCOMPARE(image.cols, 800);
        QVERIFY(cv::countNonZero(image.reshape(1) < 200) > 1000);  // something is drawn
      } else {
        std::stringstream svg;
        svg << std::ifstream(f).rdbuf();
        QVERIFY(svg.str().find("<svg") == 0 && svg.str().find("<circle") != std::string::npos);
      }
    }

    const std::size_t best = bestGroup(summary, "ate_rmse_m");
    QVERIFY(summary[best].mean[ate] <= summary[1 - best].mean[ate]);
    const nlohmann::json preset = bestPreset(summary[best], "ate_rmse_m");
    const SlamOptions options = parseSlamOptions(preset);  // loadable as a preset
    QCOMPARE(nlohmann::json(options.filter.particles), summary[best].varied["filter.particles"]);
  }

  void aFailedRunIsRecordedAndTheOthersGoOn() {
    test::TempDir dir;
    // A wrapper that fails the seed-2 runs, as a crashing run would.
    const auto wrapper = dir / "pfslam-wrapper";
    std::ofstream(wrapper) << "#!/bin/sh\ncase \" $* \" in *\" --seed 2 \"*) echo 'boom: bad "
                              "input' >&2; exit 3;; esac\n"
                           << "exec '" << pfslamBinary().string() << "' \"$@\"\n";
    std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
    const SweepSpec spec = fourRuns();
    const auto runs = expandSweep(spec);
    const SweepLayout layout{dir / "sweep"};
    const auto p = runLocally(runs, spec, layout, {wrapper, 2, true, {}}, {});
    QCOMPARE(p.done, std::size_t(2));
    QCOMPARE(p.failed, std::size_t(2));
    const auto rows = readResults(runs, layout);
    for (const auto& r : rows) {
      if (r.run.seed == 2) {
        QCOMPARE(r.status, std::string("failed"));
        QCOMPARE(r.exitStatus, 3);
        QVERIFY(r.stderrTail.find("boom: bad input") != std::string::npos);
      } else {
        QCOMPARE(r.status, std::string("ok"));
        QVERIFY(std::filesystem::exists(layout.runDir(r.run.id) / "trajectory_pf.tum"));  // kept
      }
    }
    // An executable that cannot start fails every run, and the sweep still completes.
    const auto none = runLocally(runs, spec, SweepLayout{dir / "nobin"},
                                 {dir / "no-such-pfslam", 2, false, {}}, {});
    QCOMPARE(none.failed, std::size_t(4));
    QVERIFY(readResults(runs, SweepLayout{dir / "nobin"})[0].stderrTail.find("cannot start") !=
            std::string::npos);
    // Re-running with a working pfslam runs only the failed ones and clears their records.
    const auto retry = runLocally(runs, spec, layout, {pfslamBinary(), 2, false, {}}, {});
    QCOMPARE(retry.skipped, std::size_t(2));
    QCOMPARE(retry.done, std::size_t(2));
    for (const auto& r : runs) QVERIFY(!std::filesystem::exists(layout.failure(r.id)));
  }

  void aDemoSweepLoadsItsWorldOnceAndMatchesDirectRuns() {
    test::TempDir dir;
    std::ofstream(dir / "spec.json") << R"({"datasets": ["demo:1"], "engines": ["pf"],
      "axes": [{"key": "filter.particles", "values": [4, 8]}], "seeds": [3], "run": {"end": 3}})";
    const std::string sweep = "'" + pfslamBinary().string() + "' sweep '" +
                              (dir / "spec.json").string() + "' --out '" +
                              (dir / "sweep").string() + "' --jobs 2 --keep-trajectories --quiet";
    QCOMPARE(std::system(sweep.c_str()), 0);
    const SweepLayout layout{dir / "sweep"};
    const auto cache = datasetCachePath(layout, "demo:1");
    QCOMPARE(cache, dir / "sweep" / "datasets" / "demo-1.pfds");
    QVERIFY(std::filesystem::is_regular_file(cache));
    std::size_t entries = 0;  // the cache and its lock, no temporary left behind
    for (const auto& e : std::filesystem::directory_iterator(cache.parent_path())) {
      ++entries;
      QVERIFY2(e.path() == cache || e.path().extension() == ".lock", e.path().c_str());
    }
    QCOMPARE(entries, std::size_t(2));
    const SweepPlan plan = readPlan(layout);
    QCOMPARE(plan.runs.size(), std::size_t(2));
    const SweepSpec spec = loadSweepSpec(dir / "spec.json");
    for (const auto& run : plan.runs) {
      QCOMPARE(run.source, std::string("demo:1"));  // the plan names the dataset, not the cache
      // The same run as its own `pfslam run demo:1` program, building the world itself.
      const auto direct = dir / ("direct-" + run.id);
      const pid_t pid =
          spawnProcess(pfslamBinary(), runArguments(run, spec, direct), dir / "direct.stderr");
      QCOMPARE(waitChild(pid), 0);
      const auto mine = readJson(layout.report(run.id))["engines"][0];
      const auto theirs = readJson(direct / "report.json")["engines"][0];
      QVERIFY(mine["scores"]["groundTruth"]["ate"]["rmse"].get<double>() > 0.0);
      QCOMPARE(mine["scores"].dump(), theirs["scores"].dump());
      QCOMPARE(mine["neff"].dump(), theirs["neff"].dump());
      for (const char* file : {"trajectory_pf.tum", "map.pgm", "texture.png"}) {
        QVERIFY2(!fileBytes(direct / file).empty(), file);
        QVERIFY2(fileBytes(layout.runDir(run.id) / file) == fileBytes(direct / file), file);
      }
    }
    const std::string status = commandOutput("'" + pfslamBinary().string() + "' sweep status '" +
                                             layout.root.string() + "'");
    QVERIFY2(status.find("2/2 runs done, 0 running, 0 pending, 0 failed, 0 interrupted") !=
                 std::string::npos,
             status.c_str());
  }

  void signallingTheSweepEndsItsRuns() {
    test::TempDir dir;
    nlohmann::json spec = nlohmann::json::parse(R"({"engines": ["pf"], "preset": "demo",
      "axes": [{"key": "filter.particles", "values": [20000, 20001]}]})");
    spec["datasets"] = {simFolder().string()};
    std::ofstream(dir / "spec.json") << spec.dump();
    const SweepLayout layout{dir / "sweep"};
    const pid_t sweep = spawnProcess(
        pfslamBinary(),
        {"sweep", (dir / "spec.json").string(), "--out", layout.root.string(), "--jobs", "2"},
        dir / "sweep.stderr");
    std::vector<std::filesystem::path> logs;  // the runs' logs, once both runs hold them
    QTRY_VERIFY_WITH_TIMEOUT(
        [&] {
          logs.clear();
          std::error_code ec;
          for (const auto& e : std::filesystem::directory_iterator(layout.root / "logs", ec))
            if (runLogLocked(e.path())) logs.push_back(e.path());
          return logs.size() == 2;
        }(),
        60000);
    QVERIFY(kill(sweep, SIGTERM) == 0);  // the sweep only, as `kill PID` does
    QCOMPARE(waitChild(sweep), -1);      // ended by the signal
    // The runs end too, each at its next step of 20,000 particles: on a two-core machine
    // loaded by two other runs besides the test suite, 5 s once fell short.
    for (const auto& log : logs) QTRY_VERIFY_WITH_TIMEOUT(!runLogLocked(log), 30000);
    const std::string status = commandOutput("'" + pfslamBinary().string() + "' sweep status '" +
                                             layout.root.string() + "'");
    QVERIFY2(status.find("0/2 runs done, 0 running, 0 pending, 0 failed, 2 interrupted") !=
                 std::string::npos,
             status.c_str());
  }

  void twoAxesGiveAHeatMap() {
    test::TempDir dir;
    std::vector<ResultRow> rows;  // 2 particle counts x 2 noises x 2 seeds
    const std::size_t ate = metricIndex("ate_rmse_m"), wall = metricIndex("wall_s");
    for (int particles : {10, 40}) {
      for (double noise : {0.001, 0.004}) {
        for (int seed : {1, 2}) {
          ResultRow r;
          r.run.id =
              std::to_string(particles) + "-" + std::to_string(noise) + "-" + std::to_string(seed);
          r.run.dataset = "demo:1", r.run.engine = "pf", r.run.seed = seed;
          r.run.varied = {{"filter.particles", particles}, {"motion.sigmaTheta", noise}};
          r.run.options = r.run.varied;
          r.status = "ok";
          r.metrics.assign(metricNames().size(), kMissing);
          r.metrics[ate] = 1.0 / particles + 10.0 * noise + 0.001 * seed;
          r.metrics[wall] = 0.01 * particles;
          rows.push_back(r);
        }
      }
    }
    const std::vector<std::string> keys{"filter.particles", "motion.sigmaTheta"};
    const auto summary = summarize(rows);
    QCOMPARE(summary.size(), std::size_t(4));
    const auto figures = writeSweepFigures(rows, summary, keys, "ate_rmse_m", dir.path());
    QCOMPARE(figures.size(), std::size_t(8));  // 2 x error vs option, heat map, Pareto
    const auto png = dir / "ate_rmse_m_heatmap.png";
    QVERIFY(std::find(figures.begin(), figures.end(), png) != figures.end());
    QVERIFY(std::filesystem::exists(dir / "ate_rmse_m_heatmap.svg"));
    const cv::Mat image = cv::imread(png.string());
    std::set<int> colours;  // the four cells' ramp colours (and text, axes, background)
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < image.cols; ++x) {
        const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
        if (p[0] != p[1] || p[1] != p[2]) colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
      }
    }
    QVERIFY2(colours.size() >= 4, qPrintable(QString::number(colours.size())));
  }

  void statusMapsArrayTasksToTheirShardsRuns() {
    test::TempDir dir;
    const SweepLayout layout{dir.path()};
    std::vector<SweepRun> runs;
    for (int i = 0; i < 7; ++i) runs.push_back(fakeRun(i));
    for (const char* sub : {"failed", "logs"}) std::filesystem::create_directories(dir / sub);
    std::filesystem::create_directories(layout.runDir("run0"));
    std::ofstream(layout.report("run0")) << "{}";
    std::ofstream(layout.failure("run1")) << "{}";
    std::ofstream(layout.stderrLog("run5")) << "";  // a log nobody holds: the run was killed
    // run2's process is alive: it holds the lock on its log.
    std::ofstream(layout.stderrLog("run2")) << "";
    const int fd = open(layout.stderrLog("run2").c_str(), O_RDONLY);
    QVERIFY(fd >= 0 && flock(fd, LOCK_EX) == 0);
    QVERIFY(runLogLocked(layout.stderrLog("run2")));
    QVERIFY(!runLogLocked(layout.stderrLog("run5")));

    SweepStatus st = classifyRuns(layout, runs, {});  // a local sweep, or no live task
    QCOMPARE(st.done, std::size_t(1));
    QCOMPARE(st.failed, std::size_t(1));
    QCOMPARE(st.running, std::size_t(1));
    QCOMPARE(st.pending, std::size_t(0));
    QCOMPARE(st.interrupted, std::size_t(4));

    // A 3-task array: task 0 (runs 0, 3, 6) runs, task 1 (runs 1, 4) is queued, task 2
    // (runs 2, 5) runs and its process holds run 2's log.
    st = classifyRuns(layout, runs,
                      {{"17", 0, 3, "RUNNING"}, {"17", 1, 3, "PENDING"}, {"17", 2, 3, "RUNNING"}});
    QCOMPARE(st.done, std::size_t(1));     // run 0
    QCOMPARE(st.failed, std::size_t(1));   // run 1
    QCOMPARE(st.running, std::size_t(2));  // run 3 (task 0's next run) and run 2 (locked)
    QCOMPARE(st.pending, std::size_t(3));  // run 6 after run 3, run 4 queued, run 5 after run 2
    QCOMPARE(st.interrupted, std::size_t(0));
    QCOMPARE(st.tasksRunning, std::size_t(2));
    QCOMPARE(st.tasksPending, std::size_t(1));

    close(fd);  // run 2's process ends without a report; task 2 is gone
    st = classifyRuns(layout, runs, {{"17", 0, 3, "RUNNING"}});
    QCOMPARE(st.running, std::size_t(1));      // run 3
    QCOMPARE(st.pending, std::size_t(1));      // run 6
    QCOMPARE(st.interrupted, std::size_t(3));  // runs 2, 4, 5

    {  // a live worker process (a local sweep, a shard) still has runs 4 and 5 queued
      const std::vector<const SweepRun*> queue{&runs[4], &runs[5]};
      const WorkerRecord worker(layout, queue);
      QCOMPARE(runsOfLiveWorkers(layout), (std::set<std::string>{"run4", "run5"}));
      st = classifyRuns(layout, runs, {});
      QCOMPARE(st.pending, std::size_t(2));
      QCOMPARE(st.interrupted, std::size_t(3));  // runs 2, 3, 6
    }
    QVERIFY(runsOfLiveWorkers(layout).empty());  // the worker ended: its record is gone
    QCOMPARE(classifyRuns(layout, runs, {}).interrupted, std::size_t(5));
  }
};

QTEST_GUILESS_MAIN(TestSweepLocal)
#include "test_sweep_local.moc"
