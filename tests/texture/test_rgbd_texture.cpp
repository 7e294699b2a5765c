// (a) Texture mapping of the simulated demo run (core/sim: the ECE276A robot's Kinect
// rendered in the course's conventions over a tiled/checkered/planked floor) from the
// TRUE poses, so that the test isolates the texture mapping: the texture map must agree
// with the true floor colour map (GroundTruth::floorColour, the area mean of the fine
// floor raster per 5 cm cell) over the observed cells, and cover a good part of the floor.
#include <QtTest>

#include <algorithm>
#include <cmath>

#include "geometry/pose2.h"
#include "sim/demo_dataset.h"
#include "texture/texture_mapper.h"
#include "texture_agreement.h"

using namespace pfslam;
using pfslam::test::Agreement;

class TestRgbdTexture : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { dataset_ = sim::makeDemoDataset(1); }

  // Measured (seed 1: 70 frames, 5 cm cells, stride 2, default floor band ±0.15 m, depth
  // 0.4–6 m): running mean: mean colour error 3.89, 93.1 % of cells within 20, coverage
  // 28.4 % of the world's free floor; latest: 5.59, 86.7 %, 28.4 %. The error comes from
  // tile edges and 4 cm grout lines: a cell straddling an edge mixes two colours, and one
  // Kinect disparity step is 1.2–4.4 cm of depth at 3–6 m, plus the sim's disparity
  // noise, so edge cells get the neighbour's colour; the latest-sample blend keeps that
  // noise, the running mean averages it out. Bounds: about 1.8× the measured error and
  // 6–8 points below the measured fractions; coverage 0.2 (the path sees about a
  // quarter of the floor within 6 m).
  void matchesTrueFloor_data() {
    QTest::addColumn<int>("blend");
    QTest::addColumn<double>("maxMeanError");
    QTest::addColumn<double>("minWithin20");
    QTest::newRow("runningMean") << static_cast<int>(TextureOptions::Blend::RunningMean) << 7.0
                                 << 0.85;
    QTest::newRow("latest") << static_cast<int>(TextureOptions::Blend::Latest) << 10.0 << 0.80;
  }
  void matchesTrueFloor() {
    QFETCH(int, blend);
    QFETCH(double, maxMeanError);
    QFETCH(double, minWithin20);
    QVERIFY(dataset_.groundTruth.has_value());
    QVERIFY(dataset_.rgbd.size() > 10);
    const GroundTruth& gt = *dataset_.groundTruth;
    TextureOptions o;
    o.resolution = gt.resolution;
    o.blend = static_cast<TextureOptions::Blend>(blend);
    TextureMapper mapper(o, dataset_.robot);
    std::size_t written = 0;
    for (const RgbdFrame& f : dataset_.rgbd) {
      written += mapper.integrateRgbd(f, test::truePose(gt.poses, f.t));
    }
    const auto tex = mapper.image();
    QVERIFY(tex);
    // The texture lattice is the ground truth's (both at multiples of 5 cm).
    QVERIFY(std::abs(std::remainder(tex->originX - gt.originX, gt.resolution)) < 1e-6);
    const Agreement a = test::compareWithTruth(*tex, gt);
    qInfo(
        "%s: %zu frames, %zu cell writes, %d cells, mean colour error %.2f, within 20: %.3f, "
        "coverage %.3f",
        QTest::currentDataTag(), dataset_.rgbd.size(), written, a.cells, a.meanError, a.within20,
        a.coverage);
    QVERIFY2(a.meanError < maxMeanError, qPrintable(QString("mean error %1").arg(a.meanError)));
    QVERIFY2(a.within20 > minWithin20, qPrintable(QString("within 20: %1").arg(a.within20)));
    QVERIFY2(a.coverage > 0.2, qPrintable(QString("coverage %1").arg(a.coverage)));
  }

 private:
  Dataset dataset_;
};

QTEST_GUILESS_MAIN(TestRgbdTexture)
#include "test_rgbd_texture.moc"
