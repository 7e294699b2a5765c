// Presets: strict parsing (errors name the key path), overrides, every shipped preset.
#include <QtTest>

#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "options_fixture.h"
#include "slam/slam_options.h"
#include "support/temp_dir.h"

using namespace pfslam;
using test::parseError;

class TestSlamOptions : public QObject {
  Q_OBJECT
 private slots:
  void errorsNameTheKeyPath() {
    QCOMPARE(parseError(R"({"mapping": {"logOddsHit": "high"}})"),
             std::string("mapping.logOddsHit: expected a number"));
    QCOMPARE(parseError(R"({"mapping": {"logOddsHitt": 1.0}})"),
             std::string("mapping.logOddsHitt: unknown key"));
    QCOMPARE(parseError(R"({"filtre": {}})"), std::string("filtre: unknown key"));
    QCOMPARE(parseError(R"({"filter": {"particles": 2.5}})"),
             std::string("filter.particles: expected a non-negative integer"));
    QCOMPARE(
        parseError(R"({"filter": {"resampler": "best"}})"),
        std::string(
            "filter.resampler: expected one of \"stratified\", \"systematic\", \"multinomial\""));
    QCOMPARE(parseError(R"({"scan": {"removeGround": 1}})"),
             std::string("scan.removeGround: expected true or false"));
    QCOMPARE(parseError(R"({"correlation": []})"), std::string("correlation: expected an object"));
    QCOMPARE(parseError(R"({"correlation": {"temperature": 0}})"),
             std::string("correlation.temperature: expected a positive number"));
    QCOMPARE(parseError("{}"), std::string());
  }
  void valuesAreRead() {
    const SlamOptions o = parseSlamOptions(nlohmann::json::parse(
        R"({"seed": 7, "filter": {"particles": 30, "resampler": "systematic"},
            "mapping": {"resolution": 0.025}, "correlation": {"score": "logOdds", "yawOffsets": 3}})"));
    QCOMPARE(o.seed, std::uint64_t(7));
    QCOMPARE(o.filter.particles, std::size_t(30));
    QCOMPARE(o.filter.resampler, ResampleMethod::Systematic);
    QCOMPARE(o.mapping.resolution, 0.025);
    QCOMPARE(o.correlation.score, CorrelationScore::LogOdds);
    QCOMPARE(o.correlation.yawOffsets, 3);
    QCOMPARE(o.scan.maxRange, ScanOptions{}.maxRange);  // untouched keys keep their defaults
  }
  void overridesSetNestedKeys() {
    nlohmann::json doc = nlohmann::json::parse(R"({"filter": {"particles": 10}})");
    applyOverride(doc, "filter.particles=55");
    applyOverride(doc, "mapping.resolution=0.1");
    applyOverride(doc, "filter.resampler=multinomial");  // bare word → string
    const SlamOptions o = parseSlamOptions(doc);
    QCOMPARE(o.filter.particles, std::size_t(55));
    QCOMPARE(o.mapping.resolution, 0.1);
    QCOMPARE(o.filter.resampler, ResampleMethod::Multinomial);
    applyOverride(doc, "mapping.typo=1");
    QCOMPARE(parseError(doc.dump()), std::string("mapping.typo: unknown key"));
    QVERIFY_THROWS_EXCEPTION(ConfigError, applyOverride(doc, "novalue"));
  }
  void toJsonRoundTrips() {
    SlamOptions o;
    o.seed = 99;
    o.motion.alpha3 = 0.07;
    o.correlation.score = CorrelationScore::LogOdds;
    o.filter.resampler = ResampleMethod::Systematic;
    const SlamOptions back = parseSlamOptions(toJson(o));
    QCOMPARE(toJson(back).dump(), toJson(o).dump());
    test::TempDir dir;
    saveSlamOptions(dir / "p.json", o);
    QCOMPARE(toJson(loadSlamOptions(dir / "p.json")).dump(), toJson(o).dump());
  }
  void everyShippedPresetLoads() {
    const std::filesystem::path dir =
        std::filesystem::path(PFSLAM_SOURCE_DIR_FOR_TESTS) / "resources/presets";
    int loaded = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".json") continue;
      const SlamOptions o = loadSlamOptions(entry.path());  // throws on any bad key
      QVERIFY(o.filter.particles > 0);
      ++loaded;
    }
    for (const char* family : {"default", "carmen", "ece276a", "thor", "kaist", "demo"}) {
      QVERIFY2(std::filesystem::exists(findPreset(family)), family);
    }
    QVERIFY(loaded >= 6);
    QVERIFY_THROWS_EXCEPTION(ConfigError, findPreset("no-such-preset"));
  }
  void badPresetFileNamesTheFile() {
    test::TempDir dir;
    {
      std::ofstream(dir / "bad.json") << R"({"mapping": {"resolution": "fine"}})";
      std::ofstream(dir / "broken.json") << R"({"mapping": )";
    }
    try {
      loadSlamOptions(dir / "bad.json");
      QFAIL("no error");
    } catch (const ConfigError& e) {
      const std::string m = e.what();
      QVERIFY(m.find("bad.json") != std::string::npos &&
              m.find("mapping.resolution: expected a number") != std::string::npos);
    }
    QVERIFY_THROWS_EXCEPTION(ConfigError, loadSlamOptions(dir / "broken.json"));
  }
};

QTEST_GUILESS_MAIN(TestSlamOptions)
#include "test_slam_options.moc"
