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

using namespace pfslam;

namespace {

// The true body pose at time t, linearly interpolated between the ground-truth samples.
Pose2 truePose(const std::vector<TimedPose>& poses, double t) {
  const auto it = std::lower_bound(poses.begin(), poses.end(), t,
                                   [](const TimedPose& p, double x) { return p.t < x; });
  if (it == poses.begin()) return poses.front().pose;
  if (it == poses.end()) return poses.back().pose;
  const TimedPose& a = *(it - 1);
  const TimedPose& b = *it;
  return interpolate(a.pose, b.pose, (t - a.t) / (b.t - a.t));
}

struct Agreement {
  double meanError = 0.0;  // mean absolute colour difference per channel (0…255)
  double within20 = 0.0;   // fraction of cells whose mean channel error is below 20
  double coverage = 0.0;   // observed free floor cells / free floor cells of the world
  int cells = 0;           // observed cells compared
};

// Compares every observed texture cell with the true floor cell at its centre; cells
// that are solid in the truth (walls, furniture) are skipped (they have no floor colour).
Agreement compare(const TextureImage& tex, const GroundTruth& gt) {
  Agreement a;
  double sum = 0.0;
  int good = 0;
  for (int r = 0; r < tex.colour.rows; ++r) {
    for (int c = 0; c < tex.colour.cols; ++c) {
      if (!tex.observed.at<std::uint8_t>(r, c)) continue;
      const double x = tex.originX + (c + 0.5) * tex.resolution;
      const double y = tex.originY + (r + 0.5) * tex.resolution;
      const int gc = static_cast<int>(std::floor((x - gt.originX) / gt.resolution));
      const int gr = static_cast<int>(std::floor((y - gt.originY) / gt.resolution));
      if (gc < 0 || gr < 0 || gc >= gt.floorColour.cols || gr >= gt.floorColour.rows) continue;
      if (gt.occupancy.at<std::uint8_t>(gr, gc)) continue;
      const cv::Vec3b t = gt.floorColour.at<cv::Vec3b>(gr, gc), m = tex.colour.at<cv::Vec3b>(r, c);
      const double e =
          (std::abs(t[0] - m[0]) + std::abs(t[1] - m[1]) + std::abs(t[2] - m[2])) / 3.0;
      sum += e;
      good += e < 20.0 ? 1 : 0;
      ++a.cells;
    }
  }
  const int freeCells = cv::countNonZero(gt.occupancy == 0);
  a.meanError = a.cells ? sum / a.cells : 255.0;
  a.within20 = a.cells ? static_cast<double>(good) / a.cells : 0.0;
  a.coverage = static_cast<double>(a.cells) / freeCells;
  return a;
}

}  // namespace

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
      written += mapper.integrateRgbd(f, truePose(gt.poses, f.t));
    }
    const auto tex = mapper.image();
    QVERIFY(tex);
    // The texture lattice is the ground truth's (both at multiples of 5 cm).
    QVERIFY(std::abs(std::remainder(tex->originX - gt.originX, gt.resolution)) < 1e-6);
    const Agreement a = compare(*tex, gt);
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
