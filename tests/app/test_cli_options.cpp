// `pfslam options` and the option paths of `pfslam run` (issue 13): every schema key is
// listed; --particles writes the key of each engine run and no other (it wrote
// filter.particles and rbpf.particles whatever ran); old keys in --set or a preset of
// the previous release warn once each and still apply.
#include <QProcess>
#include <QtTest>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_process.h"
#include "support/temp_dir.h"

using namespace pfslam;
using test::runCli;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = PFSLAM_SOURCE_DIR_FOR_TESTS;

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

nlohmann::json parametersOfRun(const fs::path& out, const QStringList& extra) {
  QStringList args{
      "run", "demo", "--quiet", "--end", "3", "--out", QString::fromStdString(out.string())};
  const auto r = runCli(args + extra);
  if (r.exitCode != 0) qWarning("%s", qPrintable(r.errors));
  return r.exitCode == 0 ? readJson(out / "report.json")["parameters"] : nlohmann::json();
}

}  // namespace

class TestCliOptions : public QObject {
  Q_OBJECT
 private slots:
  void optionsListsEverySchemaKey() {
    QProcess p;
    p.start(test::cliPath(), {"options", "--json"});
    QVERIFY(p.waitForFinished(30000));
    QCOMPARE(p.exitCode(), 0);
    const auto rows = nlohmann::json::parse(p.readAllStandardOutput().toStdString());
    std::map<std::string, nlohmann::json> byKey;
    for (const auto& row : rows) {
      QVERIFY(!row["help"].get<std::string>().empty());
      QVERIFY(!row["engines"].empty());
      byKey[row["key"].get<std::string>()] = row;
    }
    QCOMPARE(byKey.size(), rows.size());
    QCOMPARE(byKey.at("correlation.windowHalfCells")["max"].get<double>(), 24.0);
    QCOMPARE(byKey.at("rbpf.filter.particles")["default"].get<int>(), 30);
    QCOMPARE(byKey.at("rbpf.motion.alpha1")["unit"].get<std::string>(), std::string("rad/rad"));
    QVERIFY(!byKey.count("rbpf.particles") && !byKey.count("rbpf.srr"));  // one name each
    // Every key of a written preset is listed (and nothing else).
    test::TempDir tmp;
    const nlohmann::json params = parametersOfRun(tmp / "run", {"--engine", "dr"});
    std::size_t leaves = 0;
    const nlohmann::json flat = params.flatten();  // "/filter/particles": 100, …
    for (const auto& item : flat.items()) {
      std::string key = item.key().substr(1);
      std::replace(key.begin(), key.end(), '/', '.');
      QVERIFY2(byKey.count(key), key.c_str());
      ++leaves;
    }
    QCOMPARE(leaves, rows.size());
  }
  void particlesWritesTheKeysOfTheEnginesRun() {
    const nlohmann::json preset = readJson(kSource / "resources/presets/demo.json");
    const auto pfPreset = preset["filter"]["particles"].get<int>();
    const auto rbpfPreset = preset["rbpf"]["filter"]["particles"].get<int>();
    test::TempDir tmp;
    const nlohmann::json rbpf =
        parametersOfRun(tmp / "rbpf", {"--engine", "rbpf", "--particles", "7"});
    QCOMPARE(rbpf["rbpf"]["filter"]["particles"].get<int>(), 7);
    QCOMPARE(rbpf["filter"]["particles"].get<int>(), pfPreset);  // was 7 as well
    const nlohmann::json pf = parametersOfRun(tmp / "pf", {"--engine", "pf", "--particles", "9"});
    QCOMPARE(pf["filter"]["particles"].get<int>(), 9);
    QCOMPARE(pf["rbpf"]["filter"]["particles"].get<int>(), rbpfPreset);
    // pf alone may have more particles than rbpf's bound (10,000): rbpf's key is not set.
    const auto r =
        runCli({"run", "demo", "--quiet", "--end", "0.5", "--engine", "pf", "--particles", "20000",
                "--out", QString::fromStdString((tmp / "many").string())});
    QVERIFY2(r.exitCode == 0, qPrintable(r.errors));
  }
  void oldKeysWarnOnceAndApply() {
    test::TempDir tmp;
    const auto out = QString::fromStdString((tmp / "old").string());
    const auto r = runCli(
        {"run", "demo", "--quiet", "--end", "3", "--engine", "rbpf", "--set", "rbpf.particles=5",
         "--preset",
         QString::fromStdString((kSource / "tests/data/presets-previous/demo.json").string()),
         "--out", out});
    QVERIFY2(r.exitCode == 0, qPrintable(r.errors));
    QCOMPARE(r.errors.count("rbpf.particles is now rbpf.filter.particles"), 2);  // preset, --set
    QCOMPARE(r.errors.count("rbpf.linearUpdate is now rbpf.mapping.updateDistance"), 1);
    QCOMPARE(r.errors.count("rbpf.srr is now rbpf.motion.alpha3"), 1);
    QCOMPARE(r.errors.count("warning:"), 18);  // 17 renamed preset keys + the --set
    const nlohmann::json params = readJson(tmp / "old" / "report.json")["parameters"];
    QCOMPARE(params["rbpf"]["filter"]["particles"].get<int>(), 5);
  }
};

QTEST_GUILESS_MAIN(TestCliOptions)
#include "test_cli_options.moc"
