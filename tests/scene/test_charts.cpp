// Run charts rendered offscreen: the N_eff line and resampling marks, histogram bars,
// timing lines and error lines appear in their colours where the data puts them.
#include <QtTest>

#include "scene/charts.h"
#include "scene/offscreen_render.h"
#include "scene_fixtures.h"

using namespace pfslam;
using namespace pfslam::test;

namespace {

// Number of image columns holding at least one pixel within `tolerance` of `colour`.
int columnsWith(const cv::Mat& image, const Rgb& colour, int tolerance = 25) {
  int columns = 0;
  for (int c = 0; c < image.cols; ++c)
    for (int r = 0; r < image.rows; ++r)
      if (colourDistance(image.at<cv::Vec3b>(r, c), colour) <= tolerance) {
        ++columns;
        break;
      }
  return columns;
}

}  // namespace

class TestCharts : public QObject {
  Q_OBJECT

 private slots:
  void neffLineSpansTheRunAndResamplingIsMarked() {
    const RoomRun run = makeRoomRun();
    ChartFigure chart;
    buildNeffChart(chart, run.pfHistory);
    const cv::Mat image = renderToImage(chart, 600, 400);
    // The line covers most of the plot width; the red marks appear at the resamplings.
    QVERIFY(columnsWith(image, {0.12, 0.47, 0.71}) > 300);
    const int marks = columnsWith(image, ScenePalette{}.pfTrajectory);
    QVERIFY(marks > 30);
    ChartFigure none;  // a history without resampling: no red marks
    RunHistory flat = run.pfHistory;
    for (auto& e : flat.entries) e.stats.resampled = false;
    buildNeffChart(none, flat);
    QCOMPARE(columnsWith(renderToImage(none, 600, 400), ScenePalette{}.pfTrajectory, 10), 0);
  }

  void histogramBarsAreDrawn() {
    const RoomRun run = makeRoomRun();
    ChartFigure chart;
    buildWeightHistogram(chart, *run.pf, 20);
    const cv::Mat image = renderToImage(chart, 600, 400);
    QVERIFY(columnsWith(image, {0.13, 0.57, 0.55}, 15) > 100);
  }

  void timingAndErrorCharts() {
    const RoomRun run = makeRoomRun();
    ChartFigure timing;
    buildTimingChart(timing, run.pfHistory);
    const cv::Mat t = renderToImage(timing, 600, 400);
    QVERIFY(columnsWith(t, {1.0, 0.5, 0.05}) > 300);  // scan matching line (orange)
    ChartFigure error;
    buildErrorChart(error, {&run.pfHistory, &run.drHistory});
    const cv::Mat e = renderToImage(error, 600, 400);
    QVERIFY(columnsWith(e, ScenePalette{}.pfTrajectory) > 300);
    QVERIFY(columnsWith(e, ScenePalette{}.drTrajectory) > 300);
  }
};

QTEST_GUILESS_MAIN(TestCharts)
#include "test_charts.moc"
