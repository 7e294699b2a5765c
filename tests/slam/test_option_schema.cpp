// The option schema (common/option_schema.h, slam_options.h: slamOptionTable()): one row
// per option, every row complete; bounds from the schema; rbpf nests filter/mapping/motion;
// presets of the previous release migrate with one warning per renamed key; the engine
// helpers behind the N_eff axis and the view's thresholds.
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <set>

#include "common/error.h"
#include "options_fixture.h"
#include "slam/options_reference.h"
#include "slam/preset_migration.h"
#include "slam/slam_options.h"

using namespace pfslam;
using test::parseError;

namespace {

const std::filesystem::path kSource = PFSLAM_SOURCE_DIR_FOR_TESTS;

void flatten(const nlohmann::json& j, const std::string& path, std::set<std::string>& out) {
  for (const auto& item : j.items()) {
    const std::string key = path.empty() ? item.key() : path + "." + item.key();
    if (item.value().is_object())
      flatten(item.value(), key, out);
    else
      out.insert(key);
  }
}

// Renamed keys present in a preset document of the previous release.
std::vector<std::string> oldKeysIn(const nlohmann::json& doc) {
  std::vector<std::string> keys;
  for (const RenamedKey& r : renamedOptionKeys()) {
    std::string p = std::string("/") + r.from;
    std::replace(p.begin(), p.end(), '.', '/');
    if (doc.contains(nlohmann::json::json_pointer(p))) keys.push_back(r.from);
  }
  return keys;
}

}  // namespace

class TestOptionSchema : public QObject {
  Q_OBJECT
 private slots:
  void everyOptionHasOneCompleteRow() {
    std::set<std::string> written, declared;
    flatten(toJson(SlamOptions{}), "", written);
    for (const OptionInfo& info : slamOptionTable().infos()) {
      QVERIFY2(declared.insert(info.key).second, info.key.c_str());  // declared once
      QVERIFY2(!info.help.empty(), info.key.c_str());
      QVERIFY2(info.engines != 0, info.key.c_str());
      QVERIFY2(checkOptionValue(info, info.defaultValue).empty(), info.key.c_str());
    }
    QCOMPARE(declared, written);
    QCOMPARE(optionsJson().size(), declared.size());
  }
  void boundsComeFromTheSchema() {
    // correlation_options.cpp allowed [0, 24], the GUI [0, 20]: the schema says [0, 24].
    const OptionInfo& w = slamOptionTable().find("correlation.windowHalfCells")->info;
    QCOMPARE(w.bounds.max, 24.0);
    QCOMPARE(parseError(R"({"correlation": {"windowHalfCells": 24}})"), std::string());
    QCOMPARE(parseError(R"({"correlation": {"windowHalfCells": 25}})"),
             std::string("correlation.windowHalfCells: expected a value in [0, 24], got 25"));
    QCOMPARE(parseError(R"({"filter": {"particles": 0}})"),
             std::string("filter.particles: expected a value in [1, 100000], got 0"));
    QCOMPARE(parseError(R"({"mapping": {"freeThreshold": 0.8}})"),
             std::string("mapping.occupiedThreshold: expected 0 < freeThreshold <= "
                         "occupiedThreshold < 1"));
    // The same mapping rows and checks under rbpf (one declaration, nested).
    QCOMPARE(parseError(R"({"rbpf": {"mapping": {"freeThreshold": 0.8}}})"),
             std::string("rbpf.mapping.occupiedThreshold: expected 0 < freeThreshold <= "
                         "occupiedThreshold < 1"));
    QCOMPARE(parseError(R"({"rbpf": {"mapping": {"initialSize": 5}}})"),
             std::string("rbpf.mapping.initialSize: unknown key"));  // rbpf's grid is tiled
    QCOMPARE(parseError(R"({"rbpf": {"wideLinearWindow": 6}})"),
             std::string("rbpf.wideLinearWindow: expected a value in (0, 5], got 6"));
  }
  void rbpfNestsTheSharedComponents() {
    const SlamOptions o = parseSlamOptions(nlohmann::json::parse(
        R"({"rbpf": {"filter": {"particles": 12, "resampleRatio": 0.7},
                     "mapping": {"updateDistance": 0.3, "occupiedThreshold": 0.8},
                     "motion": {"alpha1": 0.25, "sigmaX": 0.02}}})"));
    QCOMPARE(o.rbpf.filter.particles, std::size_t{12});
    QCOMPARE(o.rbpf.filter.resampleRatio, 0.7);
    QCOMPARE(o.rbpf.mapping.updateDistance, 0.3);
    QCOMPARE(o.rbpf.gridParams().occupiedLogOdds, static_cast<float>(std::log(0.8 / 0.2)));
    QCOMPARE(o.rbpf.motion.alpha1, 0.25);
    QCOMPARE(o.filter.particles, SlamOptions{}.filter.particles);  // pf's own untouched
    QCOMPARE(o.mapping.updateDistance, SlamOptions{}.mapping.updateDistance);
  }
  void previousReleasePresetsMigrate() {
    int presets = 0, renamed = 0;
    for (const auto& entry :
         std::filesystem::directory_iterator(kSource / "tests/data/presets-previous")) {
      const std::string name = entry.path().filename().string();
      std::vector<std::string> warnings;
      const SlamOptions old = loadSlamOptions(entry.path(), &warnings);
      const std::vector<std::string> keys = oldKeysIn(readPresetDocument(entry.path()));
      QCOMPARE(warnings.size(), keys.size());  // exactly one per renamed key
      for (std::size_t i = 0; i < keys.size(); ++i) {
        const auto& to = renamedOptionKeys();
        const auto r = std::find_if(to.begin(), to.end(),
                                    [&](const RenamedKey& k) { return keys[i] == k.from; });
        QVERIFY2(warnings[i].find(keys[i]) != std::string::npos, warnings[i].c_str());
        QVERIFY2(warnings[i].find(r->to.front()) != std::string::npos, warnings[i].c_str());
        QVERIFY2(warnings[i].find(name) != std::string::npos, warnings[i].c_str());
      }
      std::vector<std::string> none;
      const SlamOptions now = loadSlamOptions(kSource / "resources/presets" / name, &none);
      QVERIFY2(none.empty(), name.c_str());  // the shipped presets use the new keys
      QCOMPARE(toJson(old).dump(), toJson(now).dump());
      ++presets;
      renamed += static_cast<int>(keys.size());
    }
    QCOMPARE(presets, 6);
    QVERIFY(renamed >= 3 * 17);  // carmen, default and demo set every renamed rbpf key
  }
  void renamedKeysInSetAndConflicts() {
    nlohmann::json doc = nlohmann::json::object();
    std::vector<std::string> warnings;
    applyOverride(doc, "rbpf.linearUpdate=0.2", &warnings);
    QCOMPARE(warnings.size(), std::size_t{1});
    QVERIFY(warnings[0].find("rbpf.mapping.updateDistance") != std::string::npos);
    QCOMPARE(parseSlamOptions(doc).rbpf.mapping.updateDistance, 0.2);
    const auto both =
        nlohmann::json::parse(R"({"rbpf": {"particles": 5, "filter": {"particles": 6}}})");
    QVERIFY(parseError(both.dump()).find("rbpf.particles: renamed to rbpf.filter.particles") == 0);
  }
  void engineHelpersPickTheEnginesOwnOptions() {
    SlamOptions o;
    o.filter.particles = 100;
    o.rbpf.filter.particles = 30;
    o.mapping.occupiedThreshold = 0.6;
    o.rbpf.mapping.occupiedThreshold = 0.9;
    QCOMPARE(engineParticles(o, "pf"), std::size_t{100});
    QCOMPARE(engineParticles(o, "rbpf"), std::size_t{30});  // the N_eff axis of an rbpf run
    QCOMPARE(engineParticles(o, "dr"), std::size_t{0});
    QCOMPARE(engineMapping(o, "rbpf").occupiedThreshold, 0.9);  // as its map image
    QCOMPARE(engineMapping(o, "pf").occupiedThreshold, 0.6);
    QCOMPARE(engineParticlesKey("rbpf"), std::string("rbpf.filter.particles"));
  }
  void optionsReferenceIsUpToDate() {
    std::ifstream in(kSource / "docs/options.md");
    QVERIFY2(in, "docs/options.md missing");
    const std::string file((std::istreambuf_iterator<char>(in)), {});
    QVERIFY2(file == optionsMarkdown(),
             "docs/options.md is out of date with the option schema: regenerate it with "
             "`build/release/app/pfslam options --markdown > docs/options.md`");
  }
};

QTEST_GUILESS_MAIN(TestOptionSchema)
#include "test_option_schema.moc"
