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

std::vector<std::string> runArgs(const fs::path& out) {
  return {test::cliPath().toStdString(),
          "run",
          "demo",
          "--quiet",
          "--end",
          "15",
          "--engine",
          "pf,dr",
          "--out",
          out.string()};
}

// fork + exec of the CLI; returns the child's pid.
pid_t spawn(const fs::path& out) {
  std::vector<std::string> args = runArgs(out);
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
    // Reference run, timed: the kill points are spread over [0, 1.2 × its duration].
    const auto t0 = std::chrono::steady_clock::now();
    pid_t pid = spawn(tmp / "reference");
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
      pid = spawn(out);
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
      QVERIFY2(!e.path().filename().string().starts_with("."), e.path().c_str());
    }
  }
};

QTEST_GUILESS_MAIN(TestRunKill)
#include "test_run_kill.moc"
