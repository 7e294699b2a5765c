// RevisitStamps (mapping/revisit_stamps.h): blocks stamped where endpoints fell, a scan
// on blocks stamped long ago is stale, blocks never seen are not, the world pose places
// the endpoints, and the table holds only the blocks seen.
#include <QtTest>

#include <cmath>

#include "mapping/revisit_stamps.h"

using namespace pfslam;

class TestRevisitStamps : public QObject {
  Q_OBJECT
 private slots:
  void staleWhereSeenLongAgo() {
    RevisitStamps stamps(1.0);  // 1 m blocks
    const std::vector<Eigen::Vector2f> wall{{3.2F, -0.5F}, {3.2F, 0.5F}, {3.2F, 1.5F}};
    stamps.stamp(wall, Pose2{}, 2.0);  // seen at 2 m of travel
    QCOMPARE(stamps.blocks(), std::size_t(3));
    QCOMPARE(stamps.staleFraction(wall, Pose2{}, 1, 30.0), 1.0);  // stamped 2 < 30
    QCOMPARE(stamps.staleFraction(wall, Pose2{}, 1, 1.0), 0.0);
    // Half the scan on old blocks, half on space never seen: 3 of 6 stale.
    std::vector<Eigen::Vector2f> mixed = wall;
    for (const auto& p : wall) mixed.emplace_back(-p.x(), p.y());
    QCOMPARE(stamps.staleFraction(mixed, Pose2{}, 1, 30.0), 0.5);
    QCOMPARE(stamps.staleFraction(mixed, Pose2{}, 3, 30.0), 0.5);  // endpoints 0 and 3
    // Seen again later: restamped, no longer stale.
    stamps.stamp({wall[0]}, Pose2{}, 40.0);
    QVERIFY(std::abs(stamps.staleFraction(wall, Pose2{}, 1, 30.0) - 2.0 / 3.0) < 1e-12);
  }
  void worldPosePlacesTheEndpoints() {
    RevisitStamps stamps(1.0);
    stamps.stamp({{1.5F, 0.5F}}, Pose2{}, 0.0);  // block (1, 0)
    // From (1, 1) turned by −90°, body (0.5, 0.5) is world (1.5, 0.5): the same block.
    const Pose2 turned{1.0, 1.0, -M_PI / 2.0};
    QCOMPARE(stamps.staleFraction({{0.5F, 0.5F}}, turned, 1, 10.0), 1.0);
    QCOMPARE(stamps.staleFraction({{0.5F, -0.5F}}, turned, 1, 10.0), 0.0);  // world (0.5, 0.5)
    // Negative coordinates get their own blocks.
    stamps.stamp({{-0.5F, -0.5F}}, Pose2{}, 0.0);
    QCOMPARE(stamps.blocks(), std::size_t(2));
    stamps.clear();
    QCOMPARE(stamps.blocks(), std::size_t(0));
    QCOMPARE(stamps.staleFraction({}, Pose2{}, 1, 10.0), 0.0);
  }
};

QTEST_GUILESS_MAIN(TestRevisitStamps)
#include "test_revisit_stamps.moc"
