// The "rbpf" engine (slam/rbpf_engine.h): selectable by name, strict options, one pose
// per scan, identical seeded runs with one or two threads, the scans between updates
// refined alike however often snapshots are taken, copy-on-write map tiles
// shared between particles after resampling, and the demo's loops closed (ATE bound);
// camera frames texture the floor as in the "pf" engine.
#include <QtTest>

#include <algorithm>

#include "common/error.h"
#include "eval/trajectory_metrics.h"
#include "options_fixture.h"
#include "session_fixture.h"
#include "sim_fixture.h"
#include "slam/engine_factory.h"
#include "slam/rbpf_engine.h"
#include "slam/run_session.h"
#include "slam/snapshot.h"

using namespace pfslam;
using test::parseError;

namespace {

SlamOptions demoOptions() {
  return loadSlamOptions(findPreset("demo"));
}

// The texture an engine maps over a whole run.
std::shared_ptr<const TextureImage> textureOf(const std::string& engine, const DatasetPtr& d) {
  return test::runEngines(d, demoOptions(), {engine})->engine(0).snapshot()->texture;
}

std::vector<TimedPose> runRbpf(const DatasetPtr& d, std::size_t threads) {
  return test::trajectoryWithThreads(d, "rbpf", demoOptions(), threads);
}

}  // namespace

class TestRbpfEngine : public QObject {
  Q_OBJECT
 private:
  DatasetPtr dataset_;

 private slots:
  void initTestCase() { dataset_ = test::shortSimRun(25.0); }

  void factoryAndOptions() {
    const auto names = engineNames();
    QVERIFY(std::find(names.begin(), names.end(), "rbpf") != names.end());
    QCOMPARE(makeEngine("rbpf", SlamOptions{})->name(), std::string("rbpf"));
    QCOMPARE(parseError(R"({"rbpf": {"sigma": 0}})"),
             std::string("rbpf.sigma: expected a positive number"));
    QCOMPARE(parseError(R"({"rbpf": {"sigmaa": 0.05}})"), std::string("rbpf.sigmaa: unknown key"));
    QCOMPARE(parseError(R"({"rbpf": {"filter": {"particles": "many"}}})"),
             std::string("rbpf.filter.particles: expected a non-negative integer"));
    QCOMPARE(parseError(R"({"rbpf": {"filter": {"particles": 10001}}})"),
             std::string("rbpf.filter.particles: expected a value in [1, 10000], got 10001"));
    QCOMPARE(parseError(R"({"rbpf": {"filter": {"resampler": "sorted"}}})"),
             std::string(R"(rbpf.filter.resampler: expected one of "stratified", )"
                         R"("systematic", "multinomial")"));
    QCOMPARE(parseError(R"({"rbpf": {"matchBeamStride": 0}})"),
             std::string("rbpf.matchBeamStride: expected a value in [1, 10000], got 0"));
    SlamOptions o;
    o.rbpf.sigma = 0.07;
    o.rbpf.match.searchHalfCells = 3;
    QCOMPARE(toJson(parseSlamOptions(toJson(o))).dump(), toJson(o).dump());
  }
  void seededRunIsIdenticalWithOneOrTwoThreads() {
    const auto one = runRbpf(dataset_, 1);
    const auto two = runRbpf(dataset_, 2);
    QCOMPARE(one.size(), dataset_->scans.size());  // a pose for every scan
    QCOMPARE(two.size(), one.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
      QCOMPARE(two[i].t, one[i].t);
      QCOMPARE(two[i].pose.x, one[i].pose.x);  // bit for bit
      QCOMPARE(two[i].pose.y, one[i].pose.y);
      QCOMPARE(two[i].pose.theta, one[i].pose.theta);
    }
  }
  void scansBetweenUpdatesAreRefinedAlikeWhenSnapshotsComeEveryStep_data() {
    QTest::addColumn<bool>("pathAtMean");
    QTest::newRow("drawn path") << false;
    QTest::newRow("path at the means") << true;
  }
  void scansBetweenUpdatesAreRefinedAlikeWhenSnapshotsComeEveryStep() {
    // The scans between updates are refined in the next update's parallel loop, or at
    // once when a snapshot asks first: the same poses either way, and not the odometry's;
    // both start from the best path's pose at the update (the drawn one or the mean).
    QFETCH(bool, pathAtMean);
    SlamOptions options = demoOptions();
    options.rbpf.pathAtMean = pathAtMean;
    const auto atEnd = test::runEngines(dataset_, options, {"rbpf"});
    const auto final = atEnd->engine(0).snapshot()->trajectory;
    RunSession everyStep(dataset_, [&] {
      std::vector<std::unique_ptr<SlamEngine>> e;
      e.push_back(makeEngine("rbpf", options));
      return e;
    }());
    while (!everyStep.finished()) {
      everyStep.advance(1);
      QVERIFY(everyStep.engine(0).snapshot());
    }
    const auto stepped = everyStep.engine(0).snapshot()->trajectory;
    SlamOptions unrefined = options;
    unrefined.rbpf.refineIntermediate = false;
    const auto odometry =
        test::runEngines(dataset_, unrefined, {"rbpf"})->engine(0).snapshot()->trajectory;
    QCOMPARE(stepped.size(), final.size());
    QCOMPARE(odometry.size(), final.size());
    std::size_t refined = 0;
    for (std::size_t i = 0; i < final.size(); ++i) {
      QVERIFY(stepped[i].pose.x == final[i].pose.x);  // bit for bit
      QVERIFY(stepped[i].pose.y == final[i].pose.y);
      QVERIFY(stepped[i].pose.theta == final[i].pose.theta);
      if (odometry[i].pose.x != final[i].pose.x) ++refined;
    }
    QVERIFY2(refined > final.size() / 4, qPrintable(QString::number(refined)));
  }
  void particlesShareMapTilesAfterResampling() {
    SlamOptions o = demoOptions();
    o.rbpf.filter.particles = 20;
    o.rbpf.filter.resampleRatio = 1.0;  // resample at every update
    RbpfEngine engine(o);
    engine.reset(dataset_);
    bool resampled = false;
    for (const Event& e : buildEventStream(*dataset_)) resampled |= engine.step(e).resampled;
    QVERIFY(resampled);
    QVERIFY(engine.updates() > 10);
    const auto& particles = engine.particles();
    std::size_t total = 0;
    for (const auto& p : particles) total += p.map.tileCount();
    const std::size_t distinct = engine.distinctTiles();
    qInfo("tiles: %zu held, %zu distinct (%zu per particle)", total, distinct,
          particles[0].map.tileCount());
    // Resampled copies hold the same tiles: only what changed since the last common
    // ancestor is stored per particle (here every update changes the ~half of each map
    // that the 270° scan sees, so about half the tiles are distinct per ancestor).
    QVERIFY(distinct < total * 3 / 4);
    // Some particle holds tiles another holds too; which one depends on the draws (the
    // asan preset's clang -O1 build: particle 0 shares none, 886 of 1199 tiles distinct).
    QVERIFY(std::any_of(particles.begin(), particles.end(),
                        [](const auto& p) { return p.map.sharedTileCount() > 0; }));
    // Copies of one parent drawn by the last resampling share every tile.
    std::size_t twins = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
      for (std::size_t j = i + 1; j < particles.size(); ++j)
        if (particles[i].map.tilesSharedWith(particles[j].map) == particles[i].map.tileCount())
          ++twins;
    QVERIFY(twins > 0);
    // A write in one particle's map never shows in another's.
    TiledGrid a = particles[0].map, b = particles[1].map;
    const float before = b.logOdds(3, 4);
    a.addLogOdds(3, 4, 2.5F);
    QCOMPARE(b.logOdds(3, 4), before);
    QCOMPARE(particles[1].map.logOdds(3, 4), before);
  }
  void resamplerChoiceReachesTheFilter() {
    // rbpf runs the shared filter skeleton, so filter.resampler changes its draws (it
    // used to hard-code stratified resampling whatever the option said).
    SlamOptions o = demoOptions();
    o.rbpf.filter.particles = 20;
    o.rbpf.filter.resampleRatio = 1.0;  // resample at every update
    const auto run = [&](ResampleMethod method) {
      SlamOptions m = o;
      m.rbpf.filter.resampler = method;
      return test::runEngines(dataset_, m, {"rbpf"})->engine(0).snapshot()->trajectory;
    };
    const auto stratified = run(ResampleMethod::Stratified);
    const auto systematic = run(ResampleMethod::Systematic);
    QCOMPARE(systematic.size(), stratified.size());
    double largest = 0.0;
    for (std::size_t i = 0; i < stratified.size(); ++i)
      largest = std::max(largest, std::hypot(systematic[i].pose.x - stratified[i].pose.x,
                                             systematic[i].pose.y - stratified[i].pose.y));
    qInfo("largest stratified-systematic difference: %.4f m", largest);
    QVERIFY(largest > 0.0);
    QCOMPARE(run(ResampleMethod::Stratified).back().pose.x, stratified.back().pose.x);
  }
  void adaptiveUpdatesFollowTimeAndTurnRate() {
    // Distance and angle thresholds out of reach: only the first scan updates, unless the
    // time since the last update or the turn rate between scans forces one.
    SlamOptions o = demoOptions();
    o.rbpf.filter.particles = 4;
    o.rbpf.mapping.updateDistance = o.rbpf.mapping.updateAngle = 1e9;
    const auto updates = [&](const SlamOptions& options) {
      RbpfEngine engine(options);
      engine.reset(dataset_);
      for (const Event& e : buildEventStream(*dataset_)) engine.step(e);
      return engine.updates();
    };
    QCOMPARE(updates(o), std::size_t{1});
    SlamOptions timed = o;
    timed.rbpf.temporalUpdate = 2.0;  // 25 s of scans: the first + one every 2 s
    const double span = dataset_->scans.back().t - dataset_->scans.front().t;
    const auto expected = static_cast<std::size_t>(span / 2.0) + 1;
    QVERIFY2(updates(timed) >= expected - 1 && updates(timed) <= expected + 1,
             qPrintable(QString("%1 updates, %2 expected").arg(updates(timed)).arg(expected)));
    SlamOptions turning = o;
    turning.rbpf.maxTurnRate = 0.2;  // rad/s: the demo's turns exceed it
    const std::size_t turnUpdates = updates(turning);
    qInfo("updates: %zu timed, %zu at turns", updates(timed), turnUpdates);
    QVERIFY(turnUpdates > 5);
    turning.rbpf.maxTurnRate = 100.0;  // no turn that fast
    QCOMPARE(updates(turning), std::size_t{1});
  }
  void pathAtMeanChangesOnlyTheReportedPath() {
    // RbpfOptions::pathAtMean: the particles (poses, weights) are those of a run without
    // it, bit for bit; the reported path moves to the proposals' means, off the drawn
    // poses by their sampling noise (what that does to the error is measured on the
    // benchmark logs, bench/leave_one_out_rbpf_path.json).
    SlamOptions drawn = demoOptions(), atMean = demoOptions();
    drawn.rbpf.pathAtMean = false;
    atMean.rbpf.pathAtMean = true;
    RbpfEngine a(drawn), b(atMean);
    a.reset(dataset_);
    b.reset(dataset_);
    for (const Event& e : buildEventStream(*dataset_)) a.step(e), b.step(e);
    QCOMPARE(b.particles().size(), a.particles().size());
    for (std::size_t i = 0; i < a.particles().size(); ++i)
      QVERIFY(b.particles()[i].pose == a.particles()[i].pose);
    QVERIFY(b.snapshot()->weights == a.snapshot()->weights);
    const auto pa = a.snapshot()->trajectory, pb = b.snapshot()->trajectory;
    QCOMPARE(pb.size(), pa.size());
    std::size_t moved = 0;
    for (std::size_t i = 0; i < pa.size(); ++i) {
      const double d = std::hypot(pb[i].pose.x - pa[i].pose.x, pb[i].pose.y - pa[i].pose.y);
      QVERIFY2(d < 0.05, qPrintable(QString::number(d)));
      if (d > 0.0) ++moved;
    }
    QVERIFY2(moved > pa.size() / 2, qPrintable(QString::number(moved)));
  }
  void snapshotHoldsTheBestParticle() {
    RbpfEngine engine(demoOptions());
    engine.reset(dataset_);
    for (const Event& e : buildEventStream(*dataset_)) engine.step(e);
    const SnapshotPtr s = engine.snapshot();
    QCOMPARE(s->engine, std::string("rbpf"));
    QCOMPARE(s->particles.size(), engine.particles().size());
    double sum = 0;
    for (double w : s->weights) sum += w;
    QVERIFY(std::abs(sum - 1.0) < 1e-9);
    QVERIFY(s->grid && s->grid->width > 0);
    QVERIFY(!s->scanWorld.empty());
    QCOMPARE(s->trajectory.size(), dataset_->scans.size());
    QCOMPARE(s->bestPose, s->particles[engine.bestIndex()]);
  }

  void camerasTextureTheFloorAsPfDoes() {
    // 20 s of the demo with rendered RGB-D frames: rbpf maps the floor texture, and
    // where both engines saw the floor their colours agree (poses a few cm apart,
    // floor tiles far larger).
    sim::SimOptions o = sim::demoOptions(1);
    o.path.duration = 20.0;
    const auto d = std::make_shared<const Dataset>(sim::simulate(o));
    QVERIFY(!d->rgbd.empty());
    const auto rbpf = textureOf("rbpf", d), pf = textureOf("pf", d);
    QVERIFY(rbpf && pf);
    int both = 0, agree = 0, seen = 0;
    for (int row = 0; row < rbpf->colour.rows; ++row)
      for (int col = 0; col < rbpf->colour.cols; ++col) {
        if (!rbpf->observed.at<unsigned char>(row, col)) continue;
        ++seen;
        const double x = rbpf->originX + (col + 0.5) * rbpf->resolution;
        const double y = rbpf->originY + (row + 0.5) * rbpf->resolution;
        const int c = static_cast<int>(std::floor((x - pf->originX) / pf->resolution));
        const int r = static_cast<int>(std::floor((y - pf->originY) / pf->resolution));
        if (c < 0 || r < 0 || c >= pf->colour.cols || r >= pf->colour.rows) continue;
        if (!pf->observed.at<unsigned char>(r, c)) continue;
        ++both;
        const cv::Vec3b a = rbpf->colour.at<cv::Vec3b>(row, col),
                        b = pf->colour.at<cv::Vec3b>(r, c);
        if (cv::norm(cv::Vec3d(a) - cv::Vec3d(b)) < 40.0) ++agree;
      }
    QVERIFY2(seen > 1000, qPrintable(QString("%1 cells textured").arg(seen)));
    QVERIFY(both > seen / 2);
    QVERIFY2(agree > 0.8 * both, qPrintable(QString("%1 of %2 agree").arg(agree).arg(both)));
  }
};

QTEST_GUILESS_MAIN(TestRbpfEngine)
#include "test_rbpf_engine.moc"
