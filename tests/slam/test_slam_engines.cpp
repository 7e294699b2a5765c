// Engines and RunSession: determinism across thread counts, first-scan map, dead
// reckoning equals the integrated motion, snapshots share unchanged grids, image
// events are no updates, cancellation; a dataset without LiDAR runs dead reckoning
// (a pose every 0.1 s) and refuses the particle filters with the reason (issue 15, 3).
#include <QtTest>

#include <cmath>

#include "common/error.h"
#include "filter/local_mean.h"
#include "motion/motion_model.h"
#include "session_fixture.h"
#include "sim_fixture.h"
#include "slam/dead_reckoning_engine.h"
#include "slam/engine_factory.h"
#include "slam/particle_slam_engine.h"
#include "slam/run_session.h"

using namespace pfslam;

namespace {

SlamOptions simOptions() {
  SlamOptions o = loadSlamOptions(findPreset("demo"));
  o.filter.particles = 40;
  o.seed = 11;
  return o;
}

std::vector<TimedPose> runPf(const DatasetPtr& d, std::size_t threads) {
  return test::trajectoryWithThreads(d, "pf", simOptions(), threads);
}

}  // namespace

class TestSlamEngines : public QObject {
  Q_OBJECT
 private:
  DatasetPtr dataset_;

 private slots:
  void initTestCase() { dataset_ = test::shortSimRun(25.0); }

  void seededRunIsIdenticalWithOneOrTwoThreads() {
    const auto one = runPf(dataset_, 1);
    const auto two = runPf(dataset_, 2);
    QCOMPARE(one.size(), dataset_->scans.size());
    QCOMPARE(two.size(), one.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
      QCOMPARE(two[i].t, one[i].t);
      QCOMPARE(two[i].pose.x, one[i].pose.x);  // bit for bit
      QCOMPARE(two[i].pose.y, one[i].pose.y);
      QCOMPARE(two[i].pose.theta, one[i].pose.theta);
    }
  }
  void firstScanMapsAtTheInitialPose() {
    ParticleSlamEngine pf(simOptions());
    pf.reset(dataset_);
    const auto events = buildEventStream(*dataset_);
    std::size_t i = 0;
    while (events[i].kind != EventKind::Scan) pf.step(events[i++]);
    const Pose2 before = pf.particles().states()[0];
    const StepStats s = pf.step(events[i]);
    QVERIFY(s.updated);
    QVERIFY(!s.resampled);
    const SnapshotPtr snap = pf.snapshot();
    QCOMPARE(snap->trajectory.size(), std::size_t(1));
    QCOMPARE(snap->trajectory[0].pose, before);  // no correlation on the first scan
    std::size_t occupied = 0;
    for (float v : snap->grid->dense()) occupied += v > 0.6F ? 1 : 0;
    QVERIFY(occupied > 100);
    QCOMPARE(snap->particles.size(), std::size_t(40));
    QCOMPARE(snap->weights.size(), std::size_t(40));
  }
  // filter.estimateRadius: the trajectory records the weighted mean of the particles near
  // the best one (filter/local_mean.h), taken before any resampling of that scan; 0 keeps
  // the best particle (the reports' method). The map is integrated at the best particle
  // whatever the radius, so the cloud and the map follow the same filter: run side by
  // side with radius 0, the particles and the grid stay bit for bit the same.
  void trajectoryRecordsTheLocalMeanOfTheCloud() {
    const double radius = 0.3;
    SlamOptions o = simOptions();
    ParticleSlamEngine atBest(o);
    o.filter.estimateRadius = radius;
    ParticleSlamEngine pf(o);
    atBest.reset(dataset_);
    pf.reset(dataset_);
    std::size_t checked = 0, apart = 0;
    for (const Event& e : buildEventStream(*dataset_)) {
      const StepStats s = pf.step(e);
      const StepStats b = atBest.step(e);
      QCOMPARE(pf.particles().states(), atBest.particles().states());
      if (e.kind != EventKind::Scan || s.resampled) continue;
      const auto& cloud = pf.particles();
      const Pose2 best = cloud.states()[cloud.bestIndex()];
      const Pose2 expected = localMean(cloud.states(), cloud.weights(), cloud.bestIndex(), radius);
      const Pose2 recorded = pf.map().trajectory().back().pose;
      QCOMPARE(recorded, expected);
      QCOMPARE(s.bestPose, expected);
      QCOMPARE(atBest.map().trajectory().back().pose, best);
      QCOMPARE(b.bestPose, best);
      ++checked;
      if (std::hypot(recorded.x - best.x, recorded.y - best.y) > 1e-4) ++apart;
    }
    QVERIFY(checked > 20);
    QVERIFY2(apart > checked / 2, "the mean should differ from the best");
    QCOMPARE(pf.map().grid().toImage().dense(), atBest.map().grid().toImage().dense());
  }
  // filter.skipStationary: while the odometry reports no motion the scans are not
  // matched, weighed or resampled on, so the cloud stands; without it (the reports') the
  // same view matched again reweighs the cloud, and resamples it when N_eff < N (ratio
  // 1). The first increment that moves is matched again.
  void stationaryScansAreSkippedWhenAsked() {
    for (const bool skip : {false, true}) {
      for (const double ratio : {0.0, 1.0}) {
        SlamOptions o = simOptions();
        o.filter.skipStationary = skip;
        o.filter.resampleRatio = ratio;
        ParticleSlamEngine pf(o);
        pf.reset(dataset_);
        const auto events = buildEventStream(*dataset_);
        std::size_t lastScan = 0;
        double t = 0.0;
        // Half the run, ending at a scan: the robot has moved, and stands from here on.
        for (std::size_t i = 0; i < events.size() / 2 || events[i - 1].kind != EventKind::Scan;
             ++i) {
          pf.step(events[i]);
          if (events[i].kind == EventKind::Scan) lastScan = events[i].index;
          t = events[i].t;
        }
        const std::vector<Pose2> cloud = pf.particles().states();
        std::vector<double> weights = pf.particles().weights();
        std::size_t resampled = 0;
        const auto standAndScan = [&](const Pose2& delta) {
          t += 0.1;
          Event motion{t, EventKind::Motion, 0, {}};
          motion.motion.delta = delta;  // OdometryDelta, metres / radians, robot frame
          pf.step(motion);
          weights = pf.particles().weights();
          resampled += pf.step(Event{t, EventKind::Scan, lastScan, {}}).resampled ? 1 : 0;
        };
        for (int k = 0; k < 10; ++k) standAndScan(Pose2{});
        if (ratio == 1.0) {
          QCOMPARE(resampled, skip ? std::size_t(0) : std::size_t(10));
          continue;
        }
        QCOMPARE(pf.particles().states() == cloud, skip);
        QCOMPARE(pf.particles().weights() == weights, skip);
        standAndScan(Pose2{0.05, 0.0, 0.0});
        QVERIFY(pf.particles().weights() != weights);  // a moving increment is matched
      }
    }
  }
  void deadReckoningIntegratesTheMotion() {
    DeadReckoningEngine dr(simOptions());
    dr.reset(dataset_);
    Pose2 expected, atLastScan;
    std::size_t scans = 0;
    for (const Event& e : buildEventStream(*dataset_)) {
      dr.step(e);
      if (e.kind == EventKind::Motion) expected = expected * motionIncrement(e.motion);
      if (e.kind == EventKind::Scan) {
        ++scans;
        atLastScan = expected;
      }
    }
    QCOMPARE(dr.pose(), expected);
    QCOMPARE(dr.map().trajectory().size(), scans);
    QCOMPARE(dr.map().trajectory().back().pose, atLastScan);
  }
  void snapshotsShareAnUnchangedGrid() {
    ParticleSlamEngine pf(simOptions());
    pf.reset(dataset_);
    const auto events = buildEventStream(*dataset_);
    std::size_t i = 0;
    while (events[i].kind != EventKind::Scan) pf.step(events[i++]);
    pf.step(events[i++]);
    const SnapshotPtr a = pf.snapshot();
    const SnapshotPtr b = pf.snapshot();
    QCOMPARE(a->grid.get(), b->grid.get());
    while (events[i].kind != EventKind::Scan) pf.step(events[i++]);
    pf.step(events[i]);
    QVERIFY(pf.snapshot()->grid.get() != a->grid.get());
    QCOMPARE(a->scansProcessed, std::size_t(1));  // the old snapshot is unchanged
  }
  void imageEventsAreNoUpdates() {
    ParticleSlamEngine pf(simOptions());
    pf.reset(dataset_);
    Event image;
    image.kind = EventKind::Rgbd;
    image.t = 1.0;
    const StepStats s = pf.step(image);
    QVERIFY(!s.updated);
    QVERIFY(!s.resampled);
    QCOMPARE(pf.snapshot()->scansProcessed, std::size_t(0));
  }
  void sessionRunsEnginesSideBySideAndCancels() {
    std::vector<std::unique_ptr<SlamEngine>> engines;
    engines.push_back(makeEngine("pf", simOptions()));
    engines.push_back(makeEngine("dr", simOptions()));
    RunSession session(dataset_, std::move(engines));
    QCOMPARE(session.advance(10), std::size_t(10));
    QCOMPARE(session.position(), std::size_t(10));
    std::size_t calls = 0;
    QVERIFY(!session.run([&](std::size_t, std::size_t) { return ++calls < 2; }));
    QVERIFY(!session.finished());
    std::stop_source stop;
    stop.request_stop();
    QVERIFY(!session.run({}, stop.get_token()));
    QVERIFY(session.run());
    QVERIFY(session.finished());
    QCOMPARE(session.stats(0).scanUpdates, dataset_->scans.size());
    QCOMPARE(session.stats(1).scanUpdates, dataset_->scans.size());
    QVERIFY(session.find("dr") != nullptr);
    QVERIFY(session.stats(0).neffMin > 0.0 && session.stats(0).neffMax <= 40.0 + 1e-9);
    QVERIFY_THROWS_EXCEPTION(ConfigError, makeEngine("ekf", SlamOptions{}));
  }
  void datasetWithoutLidarRunsDeadReckoningOnly() {
    auto noLidar = std::make_shared<Dataset>(*dataset_);
    noLidar->scans.clear();  // wheels + gyro (and images) only, like ucsd_pr2's folder
    std::vector<std::string> skipped;
    const auto runnable = runnableEngines(engineNames(), *noLidar, skipped);
    QCOMPARE(runnable, std::vector<std::string>{"dr"});
    QCOMPARE(skipped, (std::vector<std::string>{"pf: no LiDAR stream in this dataset",
                                                "rbpf: no LiDAR stream in this dataset"}));
    QVERIFY(engineUnavailableReason("dr", *noLidar).empty());
    QVERIFY(engineUnavailableReason("pf", *dataset_).empty());  // with scans: all run
    std::vector<std::unique_ptr<SlamEngine>> engines;
    engines.push_back(makeEngine("dr", simOptions()));
    RunSession session(noLidar, std::move(engines));
    QVERIFY(session.run());
    const SnapshotPtr snap = session.engine(0).snapshot();
    QCOMPARE(snap->scansProcessed, std::size_t(0));
    // One pose per 0.1 s of motion, ending where the motion integrates to.
    const double span = noLidar->endTime() - noLidar->startTime();
    QVERIFY(snap->trajectory.size() >= static_cast<std::size_t>(0.8 * span / 0.1));
    for (std::size_t i = 1; i < snap->trajectory.size(); ++i)
      QVERIFY(snap->trajectory[i].t - snap->trajectory[i - 1].t >= 0.1 - 1e-9);
    Pose2 expected;
    for (const Event& e : buildEventStream(*noLidar))
      if (e.kind == EventKind::Motion) expected = expected * motionIncrement(e.motion);
    const Pose2& last = snap->trajectory.back().pose;
    QVERIFY(std::hypot(last.x - expected.x, last.y - expected.y) < 0.5);
  }
};

QTEST_GUILESS_MAIN(TestSlamEngines)
#include "test_slam_engines.moc"
