// core/runs: a finished run (dead reckoning and the particle filter over the room log
// the GUI tests use, scored against its relations) is captured as a RunRecord, saved to
// a project folder (run.json + trajectory_<engine>.tum + thumbnail) and read back with
// the same parameters, seed, trajectories, error series and scores; the project lists
// its runs oldest first, keeps bad run folders out with a message naming the file and
// key, ignores staging folders, and deletes a run.
#include <QtTest>

#include <fstream>

#include "datasets/open_dataset.h"
#include "eval/relations.h"
#include "runs/run_capture.h"
#include "runs/run_store.h"
#include "slam/engine_factory.h"
#include "slam/run_session.h"
#include "slam/slam_options.h"
#include "support/room_log.h"
#include "support/temp_dir.h"

using namespace pfslam;

class TestRunStore : public QObject {
  Q_OBJECT
  test::TempDir dir_;
  std::filesystem::path log_;

  RunRecord captureRoomRun(std::uint64_t seed) {
    SlamOptions options;
    options.seed = seed;
    options.filter.particles = 20;
    const auto dataset = std::make_shared<const Dataset>(openDataset(log_.string(), LoadOptions{}));
    std::vector<std::unique_ptr<SlamEngine>> engines;
    engines.push_back(makeEngine("pf", options));
    engines.push_back(makeEngine("dr", options));
    RunSession session(dataset, std::move(engines), EventStreamOptions{});
    session.run();
    const std::vector<Relation> relations = readRelations(log_.parent_path() / "room.relations");
    RunCaptureInputs in;
    in.session = &session;
    in.options = &options;
    in.datasetPath = log_.string();
    in.preset = "carmen.json";
    in.relations = &relations;
    return captureRun(in);
  }

 private slots:
  void initTestCase() { log_ = test::writeRoomLog(dir_.path(), "room", 80); }

  void captureHoldsWhatDefinesAndScoresTheRun() {
    const RunRecord r = captureRoomRun(7);
    QCOMPARE(r.seed, std::uint64_t{7});
    QCOMPARE(r.parameters.at("seed").get<std::uint64_t>(), std::uint64_t{7});
    QCOMPARE(r.parameters.at("filter").at("particles").get<int>(), 20);
    QCOMPARE(r.engines.size(), std::size_t{2});
    QCOMPARE(r.engines[0].engine, std::string("pf"));
    QCOMPARE(r.engines[1].engine, std::string("dr"));
    QCOMPARE(r.label(), std::string("pf vs dr, seed 7"));
    for (const EngineRecord& e : r.engines) {
      QCOMPARE(e.trajectory.size(), std::size_t{80});  // one pose per scan
      QCOMPARE(e.error.kind, std::string("relations"));
      QVERIFY(!e.error.t.empty());
      QCOMPARE(e.error.t.size(), e.error.value.size());
      QVERIFY(e.scores.contains("relations"));
    }
    // The room log's odometry is exact: dead reckoning's relations error is ~0, and the
    // record's score is the report's number.
    const double dr = r.score(1, "relations/translationM/mean");
    QVERIFY2(dr >= 0.0 && dr < 1e-6, qPrintable(QString::number(dr)));
    QVERIFY(std::isnan(r.score(1, "relations/nothing")));
    QVERIFY(std::isnan(r.score(5, "relations/translationM/mean")));
    QVERIFY(!r.createdUtc.empty() && r.createdUtc.back() == 'Z');
  }

  void savedRunReadsBackTheSame() {
    test::TempDir project;
    RunRecord r = captureRoomRun(3);
    const std::string png = "\x89PNG fake";
    const auto folder = saveRun(project.path(), r, png);
    QVERIFY(!r.id.empty());
    QCOMPARE(folder, runFolder(project.path(), r.id));
    for (const char* file : {"run.json", "trajectory_pf.tum", "trajectory_dr.tum", "thumbnail.png"})
      QVERIFY2(std::filesystem::exists(folder / file), file);
    const RunRecord back = loadRun(folder);
    QCOMPARE(back.id, r.id);
    QCOMPARE(back.seed, r.seed);
    QCOMPARE(back.parameters, r.parameters);
    QCOMPARE(back.preset, std::string("carmen.json"));
    QCOMPARE(back.thumbnail, std::string("thumbnail.png"));
    QCOMPARE(back.engines.size(), r.engines.size());
    for (std::size_t i = 0; i < r.engines.size(); ++i) {
      QCOMPARE(back.engines[i].engine, r.engines[i].engine);
      QCOMPARE(back.engines[i].trajectory.size(), r.engines[i].trajectory.size());
      const Pose2 a = back.engines[i].trajectory.back().pose,
                  b = r.engines[i].trajectory.back().pose;
      QVERIFY(std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9 &&
              std::abs(a.theta - b.theta) < 1e-9);
      QCOMPARE(back.engines[i].error.value, r.engines[i].error.value);
      QCOMPARE(back.engines[i].scores, r.engines[i].scores);
    }
    // The parameters re-apply: they parse as a preset to the same options.
    QCOMPARE(toJson(parseSlamOptions(back.parameters)), r.parameters);
  }

  void projectListsRunsAndReportsBadOnes() {
    test::TempDir project;
    RunRecord first = captureRoomRun(1), second = captureRoomRun(2);
    first.createdUtc = "2026-01-01T10:00:00Z";
    second.createdUtc = "2026-01-01T10:00:00Z";  // same second: ids stay unique
    saveRun(project.path(), second);
    saveRun(project.path(), first);
    QVERIFY(first.id != second.id);
    // A staging folder of an interrupted save and a folder without run.json: not runs.
    std::filesystem::create_directories(project / "runs" / ".x.partial-1");
    std::filesystem::create_directories(project / "runs" / "empty");
    // A run whose run.json lacks a key: reported by file and key, the others kept.
    const auto broken = project / "runs" / "broken";
    std::filesystem::create_directories(broken);
    std::ofstream(broken / "run.json")
        << R"({"format": "pfslam-run", "version": 1, "id": "broken"})";
    const ProjectRuns runs = loadProjectRuns(project.path());
    QCOMPARE(runs.runs.size(), std::size_t{2});
    QCOMPARE(runs.problems.size(), std::size_t{1});
    QVERIFY2(QString::fromStdString(runs.problems[0]).contains("broken/run.json") &&
                 QString::fromStdString(runs.problems[0]).contains("'created'"),
             runs.problems[0].c_str());
    QCOMPARE(runs.runs[0].seed + runs.runs[1].seed, std::uint64_t{3});
    QVERIFY(runs.runs[0].id < runs.runs[1].id);
    deleteRun(project.path(), first.id);
    QCOMPARE(loadProjectRuns(project.path()).runs.size(), std::size_t{1});
    QVERIFY_THROWS_EXCEPTION(Error, deleteRun(project.path(), "empty"));
    QVERIFY(loadProjectRuns(project / "nothing-here").runs.empty());
  }

  void mistypedFieldNamesItsKeyPath() {
    RunRecord r = captureRoomRun(1);
    nlohmann::json j = toJson(r);
    j["engines"][1]["error"]["t"] = "soon";
    try {
      runRecordFromJson(j, "x/run.json");
      QFAIL("a mistyped field was accepted");
    } catch (const DataError& e) {
      QVERIFY2(
          QString(e.what()).contains("x/run.json: key 'engines[1].error.t' has the wrong type"),
          e.what());
    }
  }
};

QTEST_GUILESS_MAIN(TestRunStore)
#include "test_run_store.moc"
