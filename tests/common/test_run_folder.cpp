// RunFolder (core/common/run_folder.h): a run is staged and moved into place whole,
// report.json marks a complete run, a complete run is not replaced without force, and
// stale staging folders and temporaries of dead processes are removed.
#include <sys/wait.h>
#include <unistd.h>

#include <QtTest>
#include <fstream>

#include "common/error.h"
#include "common/run_folder.h"
#include "support/temp_dir.h"

using namespace pfslam;
namespace fs = std::filesystem;

namespace {

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

// The pid of a process that has exited (forked child, reaped).
long deadPid() {
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  return child;
}

void stageRun(const fs::path& target, const std::string& tag, bool force) {
  RunFolder folder(target, force);
  writeText(folder.staging() / "map.pgm", tag);
  writeText(folder.staging() / RunFolder::kMarker, "{}");
  folder.commit();
}

}  // namespace

class TestRunFolder : public QObject {
  Q_OBJECT

 private slots:
  void nothingIsVisibleUntilCommit() {
    test::TempDir tmp;
    const fs::path out = tmp / "run";
    {
      RunFolder folder(out, false);
      QVERIFY(fs::is_directory(folder.staging()));
      writeText(folder.staging() / "map.pgm", "a");
      QVERIFY(!fs::exists(out));
      writeText(folder.staging() / RunFolder::kMarker, "{}");
      folder.commit();
    }
    QVERIFY(RunFolder::isComplete(out));
    QCOMPARE(readText(out / "map.pgm"), std::string("a"));
    QCOMPARE(entries(tmp.path()), std::size_t(1));  // no staging folder left beside it
  }

  void abandonedRunLeavesNothing() {
    test::TempDir tmp;
    {
      RunFolder folder(tmp / "run", false);
      writeText(folder.staging() / "map.pgm", "a");
    }  // an exception before commit() unwinds here
    QCOMPARE(entries(tmp.path()), std::size_t(0));
  }

  void completeRunIsRefusedWithoutForce() {
    test::TempDir tmp;
    stageRun(tmp / "run", "first", false);
    try {
      RunFolder folder(tmp / "run", false);
      QFAIL("expected a ConfigError");
    } catch (const ConfigError& e) {
      QVERIFY(std::string(e.what()).find("complete run") != std::string::npos);
      QVERIFY(std::string(e.what()).find("--force") != std::string::npos);
    }
    QCOMPARE(readText(tmp / "run" / "map.pgm"), std::string("first"));
  }

  void forceReplacesTheWholeFolder() {
    test::TempDir tmp;
    {
      RunFolder folder(tmp / "run", false);
      writeText(folder.staging() / "trajectory_dr.tum", "old engine");
      writeText(folder.staging() / RunFolder::kMarker, "{}");
      folder.commit();
    }
    stageRun(tmp / "run", "second", true);
    QCOMPARE(readText(tmp / "run" / "map.pgm"), std::string("second"));
    QVERIFY(!fs::exists(tmp / "run" / "trajectory_dr.tum"));  // runs are not mixed
    QCOMPARE(entries(tmp.path()), std::size_t(1));
  }

  void emptyTargetIsReplacedAtomically() {
    test::TempDir tmp;
    fs::create_directory(tmp / "run");
    stageRun(tmp / "run", "a", false);
    QVERIFY(RunFolder::isComplete(tmp / "run"));
    QCOMPARE(entries(tmp / "run"), std::size_t(2));
  }

  void foreignFilesAreKeptAndTheMarkerComesLast() {
    test::TempDir tmp;
    fs::create_directory(tmp / "run");
    writeText(tmp / "run" / "slurm.log", "log");
    {
      RunFolder folder(tmp / "run", false);
      QCOMPARE(folder.staging().parent_path(), fs::absolute(tmp / "run"));
      writeText(folder.staging() / "map.pgm", "a");
      QVERIFY(!RunFolder::isComplete(tmp / "run"));
      writeText(folder.staging() / RunFolder::kMarker, "{}");
      folder.commit();
    }
    QCOMPARE(readText(tmp / "run" / "slurm.log"), std::string("log"));
    QVERIFY(RunFolder::isComplete(tmp / "run"));
    QCOMPARE(entries(tmp / "run"), std::size_t(3));
  }

  void staleStagingAndTemporariesAreRemoved() {
    test::TempDir tmp;
    const std::string dead = std::to_string(deadPid());
    fs::create_directories(tmp / (".run.partial-" + dead));
    writeText(tmp / (".run.partial-" + dead) / "map.pgm", "x");
    fs::create_directories(tmp / "run" / (".partial-" + dead));
    writeText(tmp / "run" / (".map.pgm.tmp." + dead + ".0.pgm"), "half");
    writeText(tmp / "run" / "notes.txt", "kept");
    const std::string alive = std::to_string(getppid());  // a live process's staging
    fs::create_directories(tmp / (".run.partial-" + alive));
    QCOMPARE(RunFolder::removeStale(tmp / "run"), std::size_t(3));
    QVERIFY(!fs::exists(tmp / (".run.partial-" + dead)));
    QVERIFY(fs::exists(tmp / (".run.partial-" + alive)));
    QCOMPARE(entries(tmp / "run"), std::size_t(1));
  }

  void unwritableParentIsRefusedUpFront() {
    // A parent that is a file cannot hold the folder (also as root, unlike chmod).
    test::TempDir tmp;
    writeText(tmp / "file", "x");
    try {
      RunFolder folder(tmp / "file" / "run", false);
      QFAIL("expected a ConfigError");
    } catch (const ConfigError& e) {
      QVERIFY(std::string(e.what()).find("cannot create the output folder") != std::string::npos);
    }
  }
};

QTEST_APPLESS_MAIN(TestRunFolder)
#include "test_run_folder.moc"
