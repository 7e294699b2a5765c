// The local backend end to end with the real `pfslam run` (demo, a few seconds, few
// particles): one process per run, resume skips finished runs, a failing run is recorded
// and the others go on, collect writes the tables, figures and a loadable best preset.
#include <QtTest>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "slam/slam_options.h"
#include "support/temp_dir.h"
#include "sweep/local_runner.h"
#include "sweep/sweep_figures.h"
#include "sweep/sweep_results.h"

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
        runLocally(runs, spec, layout, {pfslamBinary(), 2, false}, [&](const SweepProgress& s) {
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
    const auto again = runLocally(runs, spec, layout, {pfslamBinary(), 2, false}, {});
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
    const auto p = runLocally(runs, spec, layout, {wrapper, 2, true}, {});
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
    const auto none =
        runLocally(runs, spec, SweepLayout{dir / "nobin"}, {dir / "no-such-pfslam", 2, false}, {});
    QCOMPARE(none.failed, std::size_t(4));
    QVERIFY(readResults(runs, SweepLayout{dir / "nobin"})[0].stderrTail.find("cannot start") !=
            std::string::npos);
    // Re-running with a working pfslam runs only the failed ones and clears their records.
    const auto retry = runLocally(runs, spec, layout, {pfslamBinary(), 2, false}, {});
    QCOMPARE(retry.skipped, std::size_t(2));
    QCOMPARE(retry.done, std::size_t(2));
    for (const auto& r : runs) QVERIFY(!std::filesystem::exists(layout.failure(r.id)));
  }
};

QTEST_GUILESS_MAIN(TestSweepLocal)
#include "test_sweep_local.moc"
