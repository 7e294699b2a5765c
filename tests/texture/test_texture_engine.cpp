// Texture mapping inside the particle-filter engine: a simulated run with rendered
// Kinect frames through buildEventStream → ParticleSlamEngine. The snapshot carries a
// texture on the occupancy grid's lattice and resolution that agrees with the true floor
// colour map (now at the estimated poses, interpolated between scans); a run without
// images (time stamps only) or with texture disabled has none.
#include <QtTest>

#include <cmath>
#include <memory>

#include "data/event_stream.h"
#include "sim/demo_dataset.h"
#include "slam/particle_slam_engine.h"
#include "texture_agreement.h"

using namespace pfslam;

namespace {

std::shared_ptr<const Dataset> simRun(bool images) {
  sim::SimOptions o = sim::demoOptions(3);
  o.path.duration = 40.0;
  o.renderImages = images;
  return std::make_shared<const Dataset>(sim::simulate(o));
}

SnapshotPtr runEngine(const std::shared_ptr<const Dataset>& d, const SlamOptions& options) {
  ParticleSlamEngine engine(options);
  engine.reset(d);
  for (const Event& e : buildEventStream(*d)) engine.step(e);
  return engine.snapshot();
}

SlamOptions smallFilter() {
  SlamOptions o;
  o.filter.particles = 20;
  return o;
}

}  // namespace

class TestTextureEngine : public QObject {
  Q_OBJECT
 private slots:
  // Measured (seed 3, 40 s, 20 frames, 20 particles): mean colour error 9.96, 77.3 % of
  // cells within 20, coverage 9.9 % of the free floor. The true-pose test
  // (test_rgbd_texture) gets 3.9: the rest is the filter's pose error (decimetres: the
  // demo's ATE with 20 particles is about 0.18 m), which shifts tile edges by a few cells.
  // Bounds: error 14, coverage 5 %.
  void pfEngineTexturesTheFloor() {
    const auto d = simRun(true);
    QVERIFY(d->rgbd.size() >= 10);
    const SnapshotPtr s = runEngine(d, smallFilter());
    QVERIFY(s->texture);
    QVERIFY(s->grid);
    QCOMPARE(s->texture->resolution, s->grid->resolution);
    const double cols = (s->texture->originX - s->grid->originX) / s->grid->resolution;
    QVERIFY(std::abs(cols - std::round(cols)) < 1e-6);  // same cell lattice
    const test::Agreement a = test::compareWithTruth(*s->texture, *d->groundTruth);
    qInfo("pf engine texture: %d cells, mean colour error %.2f, within 20: %.3f, coverage %.3f",
          a.cells, a.meanError, a.within20, a.coverage);
    QVERIFY2(a.meanError < 14.0, qPrintable(QString("mean error %1").arg(a.meanError)));
    QVERIFY2(a.coverage > 0.05, qPrintable(QString("coverage %1").arg(a.coverage)));
  }

  void noTextureWithoutImagesOrWhenDisabled() {
    QVERIFY(!runEngine(simRun(false), smallFilter())->texture);
    SlamOptions off = smallFilter();
    off.texture.enabled = false;
    const auto d = simRun(true);
    QVERIFY(!runEngine(d, off)->texture);
  }
};

QTEST_GUILESS_MAIN(TestTextureEngine)
#include "test_texture_engine.moc"
