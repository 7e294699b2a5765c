// SimWorld: determinism of the generated layout, the corridor loops, exact ray casting.
#include <QtTest>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "sim/sim_world.h"

using namespace pfslam;
using namespace pfslam::sim;

class TestSimWorld : public QObject {
  Q_OBJECT

 private slots:
  void sameSeedSameWorld() {
    const SimWorld a = SimWorld::generate(7), b = SimWorld::generate(7);
    const GroundTruth ga = a.groundTruth(0.05), gb = b.groundTruth(0.05);
    QCOMPARE(ga.occupancy.size(), gb.occupancy.size());
    QCOMPARE(cv::countNonZero(ga.occupancy != gb.occupancy), 0);
    cv::Mat diff;
    cv::absdiff(ga.floorColour, gb.floorColour, diff);
    QCOMPARE(cv::countNonZero(diff.reshape(1)), 0);
  }

  void differentSeedDifferentWorld() {
    const GroundTruth a = SimWorld::generate(1).groundTruth(0.05);
    const GroundTruth b = SimWorld::generate(2).groundTruth(0.05);
    const bool sameSize = a.occupancy.size() == b.occupancy.size();
    QVERIFY(!sameSize || cv::countNonZero(a.occupancy != b.occupancy) > 1000);
  }

  // Both loops of the figure-eight route go round a solid island (the walls of a
  // central room) that is not connected to the outer walls: the free space has holes,
  // so the corridors hold loops and the route closes them.
  void corridorsHoldLoopsRoundIslands() {
    for (std::uint64_t seed : {1, 5, 9}) {
      const SimWorld w = SimWorld::generate(seed);
      const GroundTruth gt = w.groundTruth(0.05);
      cv::Mat labels, stats, centroids;
      const int n = cv::connectedComponentsWithStats(gt.occupancy, labels, stats, centroids, 8);
      const std::vector<Eigen::Vector2d>& route = w.layout().route;
      QCOMPARE(route.size(), std::size_t{10});
      QVERIFY((route.front() - route.back()).norm() < 1e-9);
      QCOMPARE(route.front(), Eigen::Vector2d(0, 0));
      // Loop 1 = route[1..4], loop 2 = route[5..8] (corner points, in cell units).
      for (int loop = 0; loop < 2; ++loop) {
        std::vector<cv::Point2f> polygon;
        for (int k = 1 + 4 * loop; k <= 4 + 4 * loop; ++k) {
          polygon.emplace_back(static_cast<float>((route[k].x() - gt.originX) / gt.resolution),
                               static_cast<float>((route[k].y() - gt.originY) / gt.resolution));
        }
        int islands = 0;
        for (int c = 1; c < n; ++c) {
          const cv::Point2f centre(static_cast<float>(centroids.at<double>(c, 0)),
                                   static_cast<float>(centroids.at<double>(c, 1)));
          const bool big = stats.at<int>(c, cv::CC_STAT_AREA) * 0.05 * 0.05 > 1.0;  // > 1 m²
          if (big && cv::pointPolygonTest(polygon, centre, false) > 0) ++islands;
        }
        QVERIFY2(islands >= 1, qPrintable(QString("seed %1 loop %2").arg(seed).arg(loop)));
      }
    }
  }

  // A hand-made world: one wall x ∈ [2, 2.2] m; rays from (0, 0.5) hit it at known ranges.
  void castRayKnownRanges() {
    Layout layout;
    layout.extent = {-1, -6, 3, 6};
    layout.solids.push_back({{2.0, -5.0, 2.2, 5.0}, {200, 200, 200}, 2.4});
    const SimWorld w(layout);
    RayHit hit = w.castRay({0.0, 0.5}, {1.0, 0.0}, 30.0);
    QVERIFY(hit.hit);
    QVERIFY(std::abs(hit.range - 2.0) < 1e-6);
    const double a = 0.6;  // radians
    hit = w.castRay({0.0, 0.5}, {std::cos(a), std::sin(a)}, 30.0);
    QVERIFY(hit.hit);
    QVERIFY(std::abs(hit.range - 2.0 / std::cos(a)) < 1e-6);
    hit = w.castRay({0.0, 0.5}, {-1.0, 0.0}, 30.0);  // away from the wall: leaves the raster
    QVERIFY(!hit.hit);
    hit = w.castRay({0.0, 0.5}, {1.0, 0.0}, 1.5);  // beyond max range
    QVERIFY(!hit.hit);
  }

  // The clearance-accelerated cast agrees with brute-force marching (1 mm steps) on a
  // generated world, for rays from random free points.
  void castRayAgreesWithMarching() {
    const SimWorld w = SimWorld::generate(3);
    cv::RNG rng(12345);
    int checked = 0;
    for (int k = 0; k < 400; ++k) {
      const Box& e = w.layout().extent;  // inside the outer walls (0.2 m in)
      const Eigen::Vector2d p(rng.uniform(e.x0 + 0.2, e.x1 - 0.2),
                              rng.uniform(e.y0 + 0.2, e.y1 - 0.2));
      if (w.solid(p)) continue;
      const double a = rng.uniform(-CV_PI, CV_PI);
      const Eigen::Vector2d d(std::cos(a), std::sin(a));
      const RayHit hit = w.castRay(p, d, 40.0);
      double r = 0.0;
      while (r < 40.0 && !w.solid(p + r * d)) r += 0.001;
      QVERIFY(hit.hit);
      QVERIFY2(std::abs(hit.range - r) <= 0.0011,
               qPrintable(QString("cast %1 vs marched %2").arg(hit.range).arg(r)));
      ++checked;
    }
    QVERIFY(checked > 100);
  }

  void groundTruthGeometry() {
    const SimWorld w = SimWorld::generate(1);
    const GroundTruth gt = w.groundTruth(0.05);
    QCOMPARE(gt.occupancy.type(), CV_8UC1);
    QCOMPARE(gt.floorColour.type(), CV_8UC3);
    QCOMPARE(gt.resolution, 0.05);
    // Every solid fine cell lies in an occupied coarse cell (row = (y − originY)/res).
    const Solid& wall = w.layout().solids.front();
    const Eigen::Vector2d c(0.5 * (wall.box.x0 + wall.box.x1), 0.5 * (wall.box.y0 + wall.box.y1));
    const int col = static_cast<int>((c.x() - gt.originX) / gt.resolution);
    const int row = static_cast<int>((c.y() - gt.originY) / gt.resolution);
    QCOMPARE(static_cast<int>(gt.occupancy.at<unsigned char>(row, col)), 255);
    // The start (world origin) is free, and its floor colour matches the fine raster's.
    const int c0 = static_cast<int>(std::floor(-gt.originX / gt.resolution));
    const int r0 = static_cast<int>(std::floor(-gt.originY / gt.resolution));
    QCOMPARE(static_cast<int>(gt.occupancy.at<unsigned char>(r0, c0)), 0);
    const cv::Vec3b fine =
        w.floorColour({gt.originX + (c0 + 0.25) * 0.05, gt.originY + (r0 + 0.25) * 0.05});
    const cv::Vec3b coarse = gt.floorColour.at<cv::Vec3b>(r0, c0);
    for (int k = 0; k < 3; ++k) QVERIFY(std::abs(fine[k] - coarse[k]) <= 40);
  }

  void rejectsBadResolution() {
    const SimWorld w = SimWorld::generate(1);
    QVERIFY_THROWS_EXCEPTION(pfslam::ConfigError, w.groundTruth(0.07));
  }
};

QTEST_GUILESS_MAIN(TestSimWorld)
#include "test_sim_world.moc"
