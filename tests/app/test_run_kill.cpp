// Crash consistency of `pfslam run --out DIR` (core/common/run_folder.h): a run killed
// with SIGKILL at a random point leaves DIR either absent or complete and valid — every
// file byte-identical to an unkilled reference run (a seeded run is deterministic),
// report.json valid JSON, no hidden temporaries inside — and whatever it left beside DIR
// is removed as stale at the next run. Before: 2 of 20 kills left map + trajectory with
// no report.json and 5 of 20 a hidden .map.pgm.tmp.* inside DIR.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QtTest>
#include <chrono>
#include <cmath>
#include <fstream>
#include <random>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_process.h"
#include "common/run_folder.h"
#include "support/temp_dir.h"

using namespace pfslam;
namespace fs = std::filesystem;

namespace {

constexpr int kKills = 50;

// Range from (x, 3) along `angle` to the walls of the room [0, 10] × [0, 6] (metres).
double wallRange(double x, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  double best = 1e9;
  if (c > 1e-9) best = std::min(best, (10.0 - x) / c);
  if (c < -1e-9) best = std::min(best, -x / c);
  if (s > 1e-9) best = std::min(best, 3.0 / s);
  if (s < -1e-9) best = std::min(best, -3.0 / s);
  return best;
}

// A small CARMEN log (a robot driving along a room, 180 beams per scan): loads and runs
// in well under a second, so 50 kills stay short; its files are those of any run.
fs::path writeRoomLog(const fs::path& dir) {
  const fs::path file = dir / "room.clf";
  std::ofstream log(file);
  log << "PARAM robot_front_laser_max 50.0 nohost 0\n";
  for (int i = 0; i < 150; ++i) {
    const double x = 2.0 + 0.03 * i, t = 1000.0 + 0.1 * i;
    log << "ODOM " << x << " 3.0 0.0 0.3 0.0 0.0 " << t - 0.01 << " nohost " << t << '\n';
    log << "FLASER 180";
    for (int b = 0; b < 180; ++b) log << ' ' << wallRange(x, -M_PI / 2 + b * M_PI / 180.0);
    log << ' ' << x << " 3.0 0.0 " << x << " 3.0 0.0 " << t << " nohost " << t << '\n';
  }
  return file;
}

std::vector<std::string> runArgs(const fs::path& log, const fs::path& out) {
  return {test::cliPath().toStdString(),
          "run",
          log.string(),
          "--quiet",
          "--engine",
          "pf,dr",
          "--out",
          out.string()};
}

// fork + exec of the CLI; returns the child's pid.
pid_t spawn(const fs::path& log, const fs::path& out) {
  std::vector<std::string> args = runArgs(log, out);
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    freopen("/dev/null", "w", stdout);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::map<std::string, std::string> folderFiles(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    files[e.path().filename().string()] = readBytes(e.path());
  }
  return files;
}

}  // namespace

class TestRunKill : public QObject {
  Q_OBJECT

 private slots:
  void killedRunsLeaveCompleteFoldersOrNone() {
    test::TempDir tmp;
    const fs::path log = writeRoomLog(tmp.path());
    // Reference run, timed: the kill points are spread over [0, 1.2 × its duration].
    const auto t0 = std::chrono::steady_clock::now();
    pid_t pid = spawn(log, tmp / "reference");
    int status = 0;
    waitpid(pid, &status, 0);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    QVERIFY(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    const auto reference = folderFiles(tmp / "reference");
    QVERIFY(reference.count("report.json") && reference.count("map.pgm") &&
            reference.count("trajectory_pf.tum") && reference.count("trajectory_dr.tum"));

    std::mt19937 rng(16);
    std::uniform_real_distribution<double> when(0.0, 1.2 * seconds);
    int complete = 0, absent = 0;
    for (int i = 0; i < kKills; ++i) {
      const fs::path out = tmp / ("run" + std::to_string(i));
      pid = spawn(log, out);
      std::this_thread::sleep_for(std::chrono::duration<double>(when(rng)));
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      if (!fs::exists(out) || fs::is_empty(out)) {
        ++absent;
        continue;
      }
      const auto files = folderFiles(out);
      QVERIFY2(files.count("report.json"), qPrintable(QString("kill %1: no report.json").arg(i)));
      QCOMPARE(files.size(), reference.size());
      for (const auto& [name, bytes] : files) {
        QVERIFY2(!name.starts_with("."), qPrintable(QString::fromStdString(name)));
        QVERIFY2(reference.count(name), qPrintable(QString::fromStdString(name)));
        if (name == "report.json") {  // wall-clock fields differ; the JSON must parse
          QVERIFY(nlohmann::json::accept(bytes));
        } else {
          QVERIFY2(bytes == reference.at(name), qPrintable(QString::fromStdString(name)));
        }
      }
      ++complete;
    }
    qInfo("%d kills: %d complete folders, %d absent (reference run %.2f s)", kKills, complete,
          absent, seconds);
    QCOMPARE(complete + absent, kKills);
    // Whatever the killed runs staged beside their folders is stale and removed.
    for (int i = 0; i < kKills; ++i) RunFolder::removeStale(tmp / ("run" + std::to_string(i)));
    for (const auto& e : fs::directory_iterator(tmp.path())) {
      if (e.path() == log) continue;
      QVERIFY2(!e.path().filename().string().starts_with("."), e.path().c_str());
    }
  }
};

QTEST_GUILESS_MAIN(TestRunKill)
#include "test_run_kill.moc"
