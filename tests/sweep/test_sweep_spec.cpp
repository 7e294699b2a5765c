// Sweep specs: strict validation naming the key path, axis and sample expansion, stable
// run ids, shards (sweep/sweep_spec.h, sweep/sweep_plan.h).
#include <QtTest>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include "common/error.h"
#include "sweep/slurm_backend.h"
#include "sweep/spec_sampling.h"
#include "sweep/sweep_plan.h"
#include "sweep/sweep_spec.h"

using namespace pfslam;
using namespace pfslam::sweep;

namespace {

nlohmann::json smallSpec() {
  return nlohmann::json::parse(R"({
    "datasets": ["demo:1"], "engines": ["pf", "dr"],
    "axes": [{"key": "filter.particles", "values": [5, 10, 20]},
             {"key": "motion.sigmaTheta", "range": {"from": 0.001, "to": 0.004, "steps": 2}}],
    "seeds": [1, 2], "run": {"end": 5}})");
}

// The ConfigError message of parsing `spec`, or "" when it parses.
std::string specError(const nlohmann::json& spec) {
  try {
    parseSweepSpec(spec, ".");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return {};
}

bool contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

class TestSweepSpec : public QObject {
  Q_OBJECT
 private slots:
  void expandsTheProduct() {
    const auto runs = expandSweep(parseSweepSpec(smallSpec(), "."));
    QCOMPARE(runs.size(), std::size_t(2 * 3 * 2 * 2));  // engines × particles × σθ × seeds
    std::set<std::string> ids;
    for (const auto& r : runs) {
      QCOMPARE(r.id.size(), std::size_t(16));
      ids.insert(r.id);
      QVERIFY(r.varied.contains("filter.particles") && r.varied.contains("motion.sigmaTheta"));
    }
    QCOMPARE(ids.size(), runs.size());
    QCOMPARE(runs.front().varied["motion.sigmaTheta"].get<double>(), 0.001);
    QCOMPARE(runs[2].varied["motion.sigmaTheta"].get<double>(), 0.004);
  }

  void idsAreStable() {
    // Same spec text in another key order and another folder: same ids; another seed: new id.
    const auto a = expandSweep(parseSweepSpec(smallSpec(), "."));
    nlohmann::json reordered = nlohmann::json::parse(smallSpec().dump());
    const auto b = expandSweep(parseSweepSpec(reordered, "/tmp"));
    QCOMPARE(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) QCOMPARE(a[i].id, b[i].id);
    auto spec = smallSpec();
    spec["seeds"] = {1, 3};
    const auto c = expandSweep(parseSweepSpec(spec, "."));
    QCOMPARE(c[0].id, a[0].id);   // seed 1
    QVERIFY(c[1].id != a[1].id);  // seed 3 vs 2
    spec = smallSpec();
    spec["run"]["end"] = 6;
    QVERIFY(expandSweep(parseSweepSpec(spec, "."))[0].id != a[0].id);
  }

  void fnvMatchesTheReferenceVectors() {
    // FNV-1a 64 test vectors (Fowler, Noll, Vo; draft-eastlake-fnv).
    QCOMPARE(fnv1a64Hex(""), std::string("cbf29ce484222325"));
    QCOMPARE(fnv1a64Hex("a"), std::string("af63dc4c8601ec8c"));
    QCOMPARE(fnv1a64Hex("foobar"), std::string("85944171f73967e8"));
  }

  void badSpecsNameTheKey() {
    auto spec = smallSpec();
    spec["axes"][0]["key"] = "filter.partcles";
    QVERIFY(contains(specError(spec), "axes[0].key: unknown option \"filter.partcles\""));
    spec = smallSpec();
    spec["axes"][1]["values"] = nlohmann::json::array();
    spec["axes"][1].erase("range");
    QVERIFY(contains(specError(spec), "axes[1].values: empty axis"));
    spec = smallSpec();
    spec["axes"][0]["values"] = {5, -3};
    const std::string range = specError(spec);
    QVERIFY2(contains(range, "axes[0].values[1]: filter.particles"), range.c_str());
    spec = smallSpec();
    spec["engines"] = {"pf", "ekf"};
    QVERIFY(contains(specError(spec), "engines[1]: unknown engine \"ekf\""));
    spec = smallSpec();
    spec["axis"] = nlohmann::json::array();
    QVERIFY(contains(specError(spec), "axis: unknown key"));
    spec = smallSpec();
    spec["datasets"] = {"sim:corridor:3"};
    QVERIFY(contains(specError(spec), "datasets[0]: \"sim:corridor:3\""));
    QVERIFY(contains(specError(spec), "unknown scenario"));
    spec["datasets"] = {"sim:fast-turns:x"};
    QVERIFY(contains(specError(spec), "SEED an unsigned integer"));
    spec["datasets"] = {"sim:fast-turns:2"};
    QVERIFY(specError(spec).empty());
    spec = smallSpec();
    spec["datasets"] = {"no/such/log.clf"};
    QVERIFY(contains(specError(spec), "no such file or folder"));
    spec = smallSpec();
    spec["axes"][1]["range"] = {{"from", 0.0}, {"to", 1.0}, {"steps", 3}, {"scale", "log"}};
    QVERIFY(contains(specError(spec), "axes[1].range: a log scale needs positive"));
    spec = smallSpec();
    spec["set"] = {{"mapping.resolutoin", 0.1}};
    QVERIFY(contains(specError(spec), "set.mapping.resolutoin: unknown option"));
    spec = smallSpec();
    spec["axes"][0]["key"] = "seed";
    QVERIFY(contains(specError(spec), "\"seed\" is swept with \"seeds\""));
    QVERIFY(specError(smallSpec()).empty());
  }

  void rangesAndIntegers() {
    const auto lin = axisValues(
        nlohmann::json::parse(R"({"range": {"from": 0, "to": 1, "steps": 3}})"), "a", false);
    QCOMPARE(lin.size(), std::size_t(3));
    QCOMPARE(lin[1].get<double>(), 0.5);
    const auto log = axisValues(
        nlohmann::json::parse(R"({"range": {"from": 1, "to": 100, "steps": 3, "scale": "log"}})"),
        "a", false);
    QCOMPARE(log[1].get<double>(), 10.0);
    // Integer options: rounded, duplicates merged (1, 1.5→2, 2, 2.5→3, 3 → 1, 2, 3).
    const auto ints = axisValues(
        nlohmann::json::parse(R"({"range": {"from": 1, "to": 3, "steps": 5}})"), "a", true);
    QCOMPARE(ints.size(), std::size_t(3));
    QVERIFY(ints[1].is_number_integer() && ints[1].get<int>() == 2);
  }

  void latinHypercubeFillsEveryStratum() {
    const auto points =
        samplePoints(nlohmann::json::parse(R"({"method": "latin-hypercube", "count": 8, "seed": 4,
          "ranges": [{"key": "a", "from": 0, "to": 8}, {"key": "b", "from": 10, "to": 18}]})"),
                     "samples", [](const std::string&, const std::string&) { return false; });
    QCOMPARE(points.points.size(), std::size_t(8));
    for (std::size_t k = 0; k < 2; ++k) {
      std::set<int> strata;
      for (const auto& p : points.points) strata.insert(int(p[k].get<double>() - (k ? 10 : 0)));
      QCOMPARE(strata.size(), std::size_t(8));  // one point in each [i, i+1)
    }
    // Sampled points cross with the grid and are validated like axis values.
    auto spec = smallSpec();
    spec["samples"] = nlohmann::json::parse(
        R"({"count": 3, "ranges": [{"key": "filter.resampleRatio", "from": 0.2, "to": 0.8}]})");
    QCOMPARE(expandSweep(parseSweepSpec(spec, ".")).size(), std::size_t(24 * 3));
    spec["samples"]["ranges"][0]["key"] = "filter.particles";
    QVERIFY(contains(specError(spec), "\"filter.particles\" is also a grid axis"));
  }

  void shardsPartitionTheRuns() {
    const auto runs = expandSweep(parseSweepSpec(smallSpec(), "."));
    std::multiset<std::string> seen;
    for (std::size_t i = 0; i < 5; ++i) {
      for (const auto& r : shardOf(runs, i, 5)) seen.insert(r.id);
    }
    QCOMPARE(seen.size(), runs.size());
    for (const auto& r : runs) QCOMPARE(seen.count(r.id), std::size_t(1));
    QVERIFY_THROWS_EXCEPTION(ConfigError, shardOf(runs, 5, 5));
  }

  void runCommandCarriesEverything() {
    const auto spec = parseSweepSpec(smallSpec(), ".");
    const auto runs = expandSweep(spec);
    const auto args = runArguments(runs[1], spec, "out/x");
    const auto has = [&](const std::string& a) {
      return std::find(args.begin(), args.end(), a) != args.end();
    };
    QVERIFY(has("demo:1") && has("pf") && has("2") && has("out/x") && has("--quiet"));
    QVERIFY(has("filter.particles=5") && has("motion.sigmaTheta=0.001") && has("--end") &&
            has("5"));
  }

  void everyShippedExampleParses() {
    const std::filesystem::path dir =
        std::filesystem::path(std::getenv("PFSLAM_SOURCE_DIR")) / "resources" / "sweeps";
    std::map<std::string, std::size_t> runs;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      runs[e.path().filename().string()] = expandSweep(loadSweepSpec(e.path())).size();
    QCOMPARE(runs.size(), std::size_t(2));
    QCOMPARE(runs["demo_particles_noise.json"], std::size_t(200));  // as its description says
    QCOMPARE(runs["demo_small.json"], std::size_t(6));
  }

  void sbatchScriptCarriesTheSlurmOptions() {
    SlurmOptions o;
    o.partition = "gpu-lab";
    o.time = "01:30:00";
    o.mem = "4G";
    o.cpusPerTask = 3;
    o.maxParallel = 8;
    o.extraLines = {"--account=lab42", "--qos=short"};
    o.keepTrajectories = true;
    const std::string script =
        sbatchScript("/opt/pfslam/bin/pfslam", "/data/spec.json", SweepLayout{"/shared/sw"}, 12, o);
    for (const char* line :
         {"#SBATCH --array=0-11%8\n", "#SBATCH --partition=gpu-lab\n", "#SBATCH --time=01:30:00\n",
          "#SBATCH --mem=4G\n", "#SBATCH --cpus-per-task=3\n", "#SBATCH --account=lab42\n",
          "#SBATCH --qos=short\n", "#SBATCH --output=/shared/sw/slurm/%A_%a.out\n",
          "exec '/opt/pfslam/bin/pfslam' sweep '/data/spec.json' --out '/shared/sw' --jobs 1 "
          "--shard \"$SLURM_ARRAY_TASK_ID/12\" --keep-trajectories\n"}) {
      QVERIFY2(script.find(line) != std::string::npos, line);
    }
    SlurmOptions few;
    few.tasks = 4;  // 4 tasks of 3 runs each; no site options given: no such lines
    const std::string small = sbatchScript("pfslam", "s.json", SweepLayout{"/shared/sw"}, 12, few);
    QVERIFY(small.find("#SBATCH --array=0-3\n") != std::string::npos);
    QVERIFY(small.find("--shard \"$SLURM_ARRAY_TASK_ID/4\"") != std::string::npos);
    for (const char* absent : {"--partition", "--time", "--mem"})
      QVERIFY2(small.find(std::string("#SBATCH ") + absent) == std::string::npos, absent);
    QCOMPARE(arrayTasks(SlurmOptions{}, 5000), std::size_t(1000));  // at most 1000 by default
  }
};

QTEST_APPLESS_MAIN(TestSweepSpec)
#include "test_sweep_spec.moc"
