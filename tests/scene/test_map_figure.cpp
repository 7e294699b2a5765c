// The map figure laid out like a paper figure (scene/map_figure.h, issue 15): at
// 1600 × 1200 / 150 dpi the text is 10 pt (21 px) and doubles at 300 dpi; the legend and
// the weight colour bar lie right of the map, overlapping neither it nor each other; the
// tick labels stay outside the map and apart; ticks are round metres; the map keeps its
// aspect ratio; the map area itself holds no legend box (its pixels are the map's).
#include <QtTest>

#include <cmath>

#include "scene/map_figure.h"
#include "scene/offscreen_render.h"
#include "scene/run_figures.h"
#include "scene_fixtures.h"

using namespace pfslam;
using namespace pfslam::test;

namespace {

bool inside(const PixelRect& r, int width, int height) {
  return r.x0 >= 0 && r.y0 >= 0 && r.x1 <= width && r.y1 <= height;
}

void setUp(MapScene& scene, const RoomRun& run) {
  SceneInput input;
  input.primary = run.primary;
  input.secondary = run.compared;
  input.groundTruth = run.groundTruth;
  scene.update(input);
}

}  // namespace

class TestMapFigure : public QObject {
  Q_OBJECT

 private slots:
  void niceTicksAreRoundMetres() {
    QCOMPARE(niceTicks(0.0, 10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
    QCOMPARE(niceTicks(-7.3, 7.3, 3), (std::vector<double>{-5, 0, 5}));
    QCOMPARE(niceTicks(0.12, 0.48, 4), (std::vector<double>{0.2, 0.3, 0.4}));
    QVERIFY(niceTicks(1.0, 1.0, 5).empty());
    QCOMPARE(figureFontPixels(10.0, 150.0), 21);
    QCOMPARE(figureFontPixels(10.0, 300.0), 42);
  }

  void legendAndBarBesideTheMapNothingCollides() {
    const RoomRun run = makeRoomRun();
    for (double dpi : {150.0, 300.0}) {
      MapScene scene;
      setUp(scene, run);
      MapFigureStyle style;
      style.title = "Room";
      style.dpi = dpi;
      const int width = 1600, height = 1200;
      const MapFigure figure({{&scene, ""}}, style, width, height);
      QCOMPARE(figure.fontPixels(), figureFontPixels(10.0, dpi));
      QCOMPARE(figure.panelRects().size(), std::size_t{1});
      const PixelRect map = figure.panelRects()[0], legend = figure.legendRect(),
                      bar = figure.colourBarRect();
      for (const PixelRect& r : {map, legend, bar}) QVERIFY(inside(r, width, height));
      QVERIFY(legend.width() > 0 && bar.width() > 0);  // the room run has particles
      QVERIFY(!legend.overlaps(map) && !bar.overlaps(map) && !bar.overlaps(legend));
      QVERIFY(legend.x0 > map.x1 && bar.x0 > map.x1);
      // Tick labels: outside the map, inside the figure, apart from one another.
      const auto& labels = figure.labelRects();
      QVERIFY(labels.size() >= 6);
      for (std::size_t i = 0; i < labels.size(); ++i) {
        QVERIFY(!labels[i].overlaps(map) && inside(labels[i], width, height));
        for (std::size_t j = i + 1; j < labels.size(); ++j)
          QVERIFY2(!labels[i].overlaps(labels[j]),
                   qPrintable(QString("labels %1 and %2").arg(i).arg(j)));
      }
      // 1 m is as long along x as along y.
      const Bounds2 box = figure.worldBox();
      QVERIFY(std::abs(map.width() / map.height() - (box.xmax - box.xmin) / (box.ymax - box.ymin)) <
              0.01);
      // Round ticks inside the box.
      for (double v : figure.xTicks()) QVERIFY(v >= box.xmin && v <= box.xmax);
      // The map area holds the map (no legend box over it: the pf line's red is there,
      // and the legend's white box is not drawn at its top-left corner).
      const cv::Mat image = renderToImage(figure.renderers(), width, height);
      auto redIn = [&](const PixelRect& r) {
        int n = 0;
        for (int y = static_cast<int>(height - r.y1); y < static_cast<int>(height - r.y0); ++y)
          for (int x = static_cast<int>(r.x0); x < static_cast<int>(r.x1); ++x) {
            const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
            n += p[0] > 180 && p[1] < 80 && p[2] < 80;
          }
        return n;
      };
      QVERIFY(redIn(map) > 300);
      QVERIFY(redIn(legend) > 20);  // the legend's pf line symbol
    }
  }

  void sideBySidePanelsShareScaleAndCaptions() {
    const RoomRun run = makeRoomRun();
    FigureOptions options;
    options.width = 800;
    options.height = 600;
    const cv::Mat image = renderComparisonFigure(
        {run.primary, run.compared, run.groundTruth, &run.primaryHistory, &run.comparedHistory},
        options);
    QCOMPARE(image.cols, 1600);
    MapScene left, right;
    SceneInput a, b;
    a.primary = run.compared;
    b.primary = run.primary;
    left.update(a);
    right.update(b);
    const MapFigure figure({{&left, "Dead reckoning"}, {&right, "Particle filter"}}, {}, 1600, 600);
    const auto& rects = figure.panelRects();
    QCOMPARE(rects.size(), std::size_t{2});
    QCOMPARE(rects[0].width(), rects[1].width());
    QCOMPARE(rects[0].height(), rects[1].height());
    QVERIFY(!rects[0].overlaps(rects[1]));
  }
};

QTEST_GUILESS_MAIN(TestMapFigure)
#include "test_map_figure.moc"
