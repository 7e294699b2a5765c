// Stress scenarios on disk (sim/scenario_export.h): the CARMEN log writer's output reads
// back exactly through the project's CARMEN loader (FLASER and ROBOTLASER1, any beam
// count, mounting offset), the relations file beside it has the Kümmerle format and
// sampling, `pfslam sim --scenario` writes both and `pfslam run` scores against them;
// an unknown scenario and a laser the engines cannot use are refused (exit 2).
#include <QProcess>
#include <QtTest>

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.h"
#include "datasets/open_dataset.h"
#include "eval/relations.h"
#include "geometry/angle.h"
#include "io/carmen_loader.h"
#include "io/io_test_util.h"
#include "io/laser_usability.h"
#include "sim/carmen_writer.h"
#include "sim/relations_sampler.h"
#include "sim/scenario_export.h"
#include "support/temp_dir.h"

using namespace pfslam;
using namespace pfslam::sim;

namespace {

QString cliPath() {
  return qEnvironmentVariable("PFSLAM_BINARY_DIR") + "/app/pfslam";
}

int runCli(const QStringList& args, QString* errors = nullptr) {
  QProcess p;
  p.start(cliPath(), args);
  if (!p.waitForFinished(200000)) return -1;
  if (errors) *errors = QString::fromUtf8(p.readAllStandardError());
  return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

// Every field the loader fills from a laser or ODOM line equals the written record.
void compareDatasets(const Dataset& loaded, const Dataset& written) {
  QCOMPARE(loaded.format, std::string("carmen"));
  QCOMPARE(loaded.scans.size(), written.scans.size());
  for (std::size_t k = 0; k < written.scans.size(); ++k) {
    const Scan& a = loaded.scans[k];
    const Scan& b = written.scans[k];
    QCOMPARE(a.t, b.t);
    QCOMPARE(a.angleMin, b.angleMin);
    QCOMPARE(a.angleIncrement, b.angleIncrement);
    QCOMPARE(a.rangeMin, b.rangeMin);
    QCOMPARE(a.rangeMax, b.rangeMax);
    QVERIFY(a.ranges == b.ranges);
    QVERIFY(a.odometry && *a.odometry == *b.odometry);
  }
  QCOMPARE(loaded.odometry.size(), written.odometry.size());
  for (std::size_t k = 0; k < written.odometry.size(); ++k) {
    QCOMPARE(loaded.odometry[k].t, written.odometry[k].t);
    QVERIFY(loaded.odometry[k].pose == written.odometry[k].pose);
    QCOMPARE(loaded.odometry[k].tv, written.odometry[k].tv);
    QCOMPARE(loaded.odometry[k].rv, written.odometry[k].rv);
  }
  const Pose2 m = loaded.robot.lidarPose2(), e = written.robot.lidarPose2();
  QVERIFY(std::abs(m.x - e.x) < 1e-12 && std::abs(m.y - e.y) < 1e-12 &&
          std::abs(m.theta - e.theta) < 1e-12);
  QCOMPARE(loaded.robot.motionSource, MotionSource::Odometry);
}

std::size_t lineCount(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() ? 0 : 1;
  return n;
}

// A dataset of `scans` scans of `beams` beams (every beam valid, 2 m) with odometry.
Dataset syntheticLog(std::size_t scans, const LaserConfig& laser) {
  Dataset d;
  d.name = "synthetic";
  d.robot.motionSource = MotionSource::Odometry;
  for (std::size_t k = 0; k < scans; ++k) {
    Scan s = scanGeometry(laser);
    s.t = 10.0 + 0.2 * static_cast<double>(k);
    s.ranges.assign(static_cast<std::size_t>(laser.beams), 2.0F);
    s.odometry = Pose2{0.1 * static_cast<double>(k), 0.0, 0.0};
    d.scans.push_back(s);
  }
  return d;
}

}  // namespace

class TestScenarioExport : public QObject {
  Q_OBJECT

 private slots:
  // FLASER (180, 360 beams, x offset) and ROBOTLASER1 (181, 361, 360 over 179.5°, x and y
  // offsets): every record the loader reads back equals the simulated one, bit for bit.
  void carmenRoundTrip() {
    for (std::uint64_t seed : {1, 2, 3, 4, 5}) {
      const ScenarioRun run = makeScenarioRun("laser-variants", seed);
      test::TempDir tmp;
      const ScenarioFiles files = writeScenario(run, tmp.path(), ScenarioFormat::Carmen);
      QCOMPARE(files.log.filename().string(), "laser-variants-" + std::to_string(seed) + ".clf");
      std::ifstream in(files.log);
      std::string text((std::istreambuf_iterator<char>(in)), {});
      QVERIFY(text.find(run.laser.robotLaser ? "\nROBOTLASER1 " : "\nFLASER ") !=
              std::string::npos);
      QVERIFY(text.find("\nODOM ") != std::string::npos);
      QVERIFY(text.find("\nPARAM robot_frontlaser_offset ") != std::string::npos);
      const Dataset loaded = CarmenLoader().load(files.log.string(), {}, {}, {});
      compareDatasets(loaded, run.dataset);
      QCOMPARE(loaded.metadata.at("carmen.reordered_scans"), std::string("0"));
    }
  }

  // FLASER cannot carry a lateral offset or a field of view other than 180° from −90°.
  void flaserLimits() {
    test::TempDir tmp;
    LaserConfig wide = robotLaserConfig(271, -135.0, 270.0);
    const Dataset d = syntheticLog(3, wide);
    QVERIFY_THROWS_EXCEPTION(ConfigError, writeCarmenLog(d, tmp / "x.clf", {false}));
    writeCarmenLog(d, tmp / "x.clf", {true});
    compareDatasets(CarmenLoader().load((tmp / "x.clf").string(), {}, {}, {}), d);
    Dataset lateral = syntheticLog(3, flaserConfig(180));
    lateral.robot.lidarToBody.translation().y() = 0.05;
    QVERIFY_THROWS_EXCEPTION(ConfigError, writeCarmenLog(lateral, tmp / "y.clf", {false}));
  }

  // The relations file: 8 fields a line, read back equal; sequential relations chain
  // consecutive nodes (≤ 0.4 m / 0.35 rad apart plus one scan step); revisits relate poses
  // ≤ 1.5 m and ≤ 60° apart driven ≥ 15 m apart; every delta is the true relative motion
  // and every time is a scan time of the log.
  void relationsFormatAndSampling() {
    const ScenarioRun run = makeScenarioRun("laser-variants", 1);
    test::TempDir tmp;
    const ScenarioFiles files = writeScenario(run, tmp.path(), ScenarioFormat::Carmen);
    const std::vector<Relation> read = readRelations(files.relations);
    const SampledRelations& s = files.sampled;
    QCOMPARE(read.size(), s.relations.size());
    QCOMPARE(lineCount(files.relations), read.size());
    QVERIFY(s.sequential > 100 && s.revisits >= 10);
    std::ifstream in(files.relations);
    std::string first;
    std::getline(in, first);
    std::istringstream fields(first);
    std::vector<std::string> tokens;
    for (std::string t; fields >> t;) tokens.push_back(t);
    QCOMPARE(tokens.size(), std::size_t{8});
    QCOMPARE(tokens[4], std::string("0"));
    auto truthAt = [&](double t) {
      const auto it = std::find_if(run.scanTruth.begin(), run.scanTruth.end(),
                                   [&](const TimedPose& p) { return p.t == t; });
      return it == run.scanTruth.end() ? std::optional<Pose2>() : std::optional(it->pose);
    };
    for (std::size_t k = 0; k < read.size(); ++k) {
      const Relation& r = read[k];
      QCOMPARE(r.t1, s.relations[k].t1);
      QCOMPARE(r.t2, s.relations[k].t2);
      const auto a = truthAt(r.t1), b = truthAt(r.t2);
      QVERIFY2(a && b, "a relation time is not a scan time");
      const Pose2 delta = Pose2::between(*a, *b);
      QVERIFY(std::abs(delta.x - r.delta.x) < 1e-8 && std::abs(delta.y - r.delta.y) < 1e-8 &&
              std::abs(wrapAngle(delta.theta - r.delta.theta)) < 1e-8);
      const double dist = std::hypot(delta.x, delta.y);
      if (k < s.sequential) {
        QVERIFY(r.t2 > r.t1);
        if (k > 0) QCOMPARE(r.t1, read[k - 1].t2);
        QVERIFY(dist < 0.4 + 0.2 && std::abs(delta.theta) < 0.35 + 0.3);
      } else {
        QVERIFY(dist <= 1.5 && std::abs(wrapAngle(delta.theta)) <= degToRad(60.0) + 1e-9);
        QVERIFY(r.t2 - r.t1 > 15.0 / 0.5);  // 15 m driven at ≤ 0.5 m/s
      }
    }
  }

  // `pfslam sim --scenario` writes the log and relations; `pfslam run` finds the relations
  // beside the log and scores every one of them.
  void cliScenarioRunScored() {
    test::TempDir tmp;
    QString errors;
    QCOMPARE(runCli({"sim", "--scenario", "laser-variants", "--seed", "2", "--out",
                     QString::fromStdString(tmp.path().string()), "--quiet"},
                    &errors),
             0);
    const auto log = tmp / "laser-variants-2.clf";
    QVERIFY(std::filesystem::exists(log));
    const std::size_t relations = lineCount(tmp / "laser-variants-2.relations");
    QVERIFY(relations > 100);
    const auto out = tmp / "run";
    QVERIFY2(runCli({"run", QString::fromStdString(log.string()), "--engine", "dr", "--preset",
                     "carmen", "--out", QString::fromStdString(out.string()), "--quiet"},
                    &errors) == 0,
             qPrintable(errors));
    std::ifstream in(out / "report.json");
    std::string report((std::istreambuf_iterator<char>(in)), {});
    QVERIFY(report.find("\"scored\": " + std::to_string(relations)) != std::string::npos ||
            report.find("\"scored\":" + std::to_string(relations)) != std::string::npos);
  }

  void cliUnknownScenarioListsKnown() {
    test::TempDir tmp;
    QString errors;
    QCOMPARE(runCli({"sim", "--scenario", "corridor", "--out",
                     QString::fromStdString(tmp.path().string())},
                    &errors),
             2);
    QVERIFY2(errors.contains("unknown scenario \"corridor\""), qPrintable(errors));
    for (const auto& n : scenarioNames()) QVERIFY(errors.contains(QString::fromStdString(n)));
    QCOMPARE(runCli({"sim", "--scenario", "big-loop", "--format", "rosbag", "--out",
                     QString::fromStdString(tmp.path().string())},
                    &errors),
             2);
    QVERIFY2(errors.contains("carmen or ece276a"), qPrintable(errors));
  }

  // Fewer than 30 valid beams per scan, or a field of view under 60°: a DataError with
  // the count (laserUsability), and `pfslam run` exits 2 naming it.
  void unusableLaserRefused() {
    test::TempDir tmp;
    const Dataset few = syntheticLog(5, flaserConfig(20));
    writeCarmenLog(few, tmp / "few.clf", {false});
    const Dataset narrow = syntheticLog(5, robotLaserConfig(100, -25.0, 50.0));
    writeCarmenLog(narrow, tmp / "narrow.clf", {true});
    Dataset sparse = syntheticLog(5, flaserConfig(180));
    for (Scan& s : sparse.scans) std::fill(s.ranges.begin() + 29, s.ranges.end(), 0.0F);
    QCOMPARE(laserUsability(sparse).medianValidBeams, std::size_t{29});
    QVERIFY_THROWS_EXCEPTION(DataError, checkLaserUsable(sparse));
    for (Scan& s : sparse.scans) s.ranges[29] = 2.0F;  // 30 valid beams: usable
    checkLaserUsable(sparse);
    QString errors;
    QCOMPARE(runCli({"run", QString::fromStdString((tmp / "few.clf").string()), "--engine", "dr",
                     "--out", QString::fromStdString((tmp / "o1").string()), "--quiet"},
                    &errors),
             2);
    QVERIFY2(errors.contains("few.clf") && errors.contains("20 valid beams per scan") &&
                 errors.contains("at least 30"),
             qPrintable(errors));
    QCOMPARE(runCli({"run", QString::fromStdString((tmp / "narrow.clf").string()), "--engine", "dr",
                     "--out", QString::fromStdString((tmp / "o2").string()), "--quiet"},
                    &errors),
             2);
    QVERIFY2(errors.contains("field of view is 50.0 deg") && errors.contains("at least 60"),
             qPrintable(errors));
    QVERIFY(!std::filesystem::exists(tmp / "o2" / "report.json"));
  }

  // openDataset("sim:NAME:SEED") holds the scenario in memory; an unknown name lists them.
  void openScenarioByName() {
    const Dataset d = openDataset("sim:laser-variants:2");
    const ScenarioRun run = makeScenarioRun("laser-variants", 2);
    QCOMPARE(d.format, std::string("carmen"));
    QCOMPARE(d.name, std::string("laser-variants-2"));
    QCOMPARE(d.scans.size(), run.dataset.scans.size());
    QVERIFY(d.scans.back().ranges == run.dataset.scans.back().ranges);
    QVERIFY(d.groundTruth.has_value());
    PFSLAM_EXPECT_DATA_ERROR(openDataset("sim:corridor:1"), "sim:corridor:1", "unknown scenario",
                             "long-corridor", "big-loop");
    PFSLAM_EXPECT_DATA_ERROR(openDataset("sim:big-loop:x"), "SEED");
  }

  // The ECE276A flavour loads as a sim folder with the scenario's beam count and truth.
  void ece276aFlavour() {
    const ScenarioRun run = makeScenarioRun("laser-variants", 4);
    test::TempDir tmp;
    writeScenario(run, tmp / "f", ScenarioFormat::Ece276a);
    const Dataset d = openDataset((tmp / "f").string());
    QCOMPARE(d.format, std::string("ece276a"));
    QCOMPARE(d.scans.size(), run.dataset.scans.size());
    QCOMPARE(d.scans.front().ranges.size(), std::size_t{361});
    QVERIFY(!d.wheelTicks.empty() && !d.imu.empty());
    QVERIFY(d.groundTruth && d.groundTruth->poses.size() > 100);
  }
};

QTEST_GUILESS_MAIN(TestScenarioExport)
#include "test_scenario_export.moc"
