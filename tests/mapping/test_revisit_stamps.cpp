// RevisitStamps (mapping/revisit_stamps.h) and the revisit decision (RevisitCounts):
// blocks stamped where near endpoints fell; a scan's near endpoints counted as recent,
// stale or unvisited by their blocks' stamps; far endpoints neither stamp nor count; the
// world pose places the endpoints; a revisit is a scan that runs into old map rather
// than new space.
#include <QtTest>

#include <cmath>

#include "mapping/revisit_stamps.h"

using namespace pfslam;

class TestRevisitStamps : public QObject {
  Q_OBJECT
 private slots:
  void countsByStamp() {
    RevisitStamps stamps(1.0);  // 1 m blocks
    const std::vector<Eigen::Vector2f> wall{{3.2F, -0.5F}, {3.2F, 0.5F}, {3.2F, 1.5F}};
    stamps.stamp(wall, Pose2{}, 2.0, 10.0);  // visited at 2 m of travel
    QCOMPARE(stamps.blocks(), std::size_t(3));
    RevisitCounts n = stamps.count(wall, Pose2{}, 1, 30.0, 10.0);  // stamped 2 < 30
    QCOMPARE(n.stale, std::size_t(3));
    QCOMPARE(n.recent + n.unvisited, std::size_t(0));
    n = stamps.count(wall, Pose2{}, 1, 1.0, 10.0);
    QCOMPARE(n.recent, std::size_t(3));
    // Mirrored endpoints fall on blocks never visited; every 3rd endpoint: 0 and 3.
    std::vector<Eigen::Vector2f> mixed = wall;
    for (const auto& p : wall) mixed.emplace_back(-p.x(), p.y());
    n = stamps.count(mixed, Pose2{}, 3, 30.0, 10.0);
    QCOMPARE(n.stale, std::size_t(1));
    QCOMPARE(n.unvisited, std::size_t(1));
    // Visited again later: restamped, recent.
    stamps.stamp({wall[0]}, Pose2{}, 40.0, 10.0);
    n = stamps.count(wall, Pose2{}, 1, 30.0, 10.0);
    QCOMPARE(n.recent, std::size_t(1));
    QCOMPARE(n.stale, std::size_t(2));
  }
  void worldPosePlacesTheEndpoints() {
    RevisitStamps stamps(1.0);
    stamps.stamp({{1.5F, 0.5F}}, Pose2{}, 0.0, 10.0);  // block (1, 0)
    // From (1, 1) turned by −90°, body (0.5, 0.5) is world (1.5, 0.5): the same block;
    // body (0.5, −0.5) is world (0.5, 0.5), never visited.
    const Pose2 turned{1.0, 1.0, -M_PI / 2.0};
    QCOMPARE(stamps.count({{0.5F, 0.5F}}, turned, 1, 10.0, 10.0).stale, std::size_t(1));
    QCOMPARE(stamps.count({{0.5F, -0.5F}}, turned, 1, 10.0, 10.0).unvisited, std::size_t(1));
    // Negative coordinates get their own blocks; endpoints beyond the range neither
    // stamp nor count.
    stamps.stamp({{-0.5F, -0.5F}, {12.0F, 0.0F}}, Pose2{}, 0.0, 10.0);
    QCOMPARE(stamps.blocks(), std::size_t(2));
    const RevisitCounts n = stamps.count({{1.5F, 0.5F}, {30.0F, 0.0F}}, Pose2{}, 1, 10.0, 10.0);
    QCOMPARE(n.stale + n.recent + n.unvisited, std::size_t(1));
    stamps.clear();
    QCOMPARE(stamps.blocks(), std::size_t(0));
  }
  void revisitNeedsOldMapAhead() {
    RevisitCounts n;
    n.recent = 500;  // driving on through what was just mapped
    QVERIFY(!n.revisit(0.5));
    n.unvisited = 40;  // exploring: new space ahead
    n.stale = 9;
    QVERIFY(!n.revisit(0.5));
    n.stale = 41;  // back in a place mapped long ago: more old map than new space
    QVERIFY(n.revisit(0.5));
    n.unvisited = 0;
    n.stale = RevisitCounts::kMinStale - 1;  // too few endpoints to say
    QVERIFY(!n.revisit(0.5));
  }
};

QTEST_GUILESS_MAIN(TestRevisitStamps)
#include "test_revisit_stamps.moc"
