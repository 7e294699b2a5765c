// Run charts rendered offscreen: the N_eff line and resampling marks, histogram bars,
// timing lines and error lines appear in their colours where the data puts them.
#include <QtTest>

#include <vtkChartXY.h>
#include <vtkPlot.h>
#include <vtkTable.h>
#include <vtkVariant.h>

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

  void timeAxesCountFromTheRunStart() {
    // CARMEN-like stamps (Unix time): every chart's x values start near 0, not 9.8e8.
    const RoomRun run = makeRoomRun();
    RunHistory pf = run.pfHistory, dr = run.drHistory;
    constexpr double kEpoch = 9.8e8;
    for (RunHistory* h : {&pf, &dr})
      for (auto& e : h->entries) e.stats.t += kEpoch;
    const double first = run.pfHistory.entries.front().stats.t;
    std::vector<double> updates;  // times of the scan updates, where both charts have rows
    for (const auto& e : run.pfHistory.entries)
      if (e.stats.updated) updates.push_back(e.stats.t);
    QVERIFY(updates.size() > 2);
    auto xRange = [](const ChartFigure& f) {
      vtkTable* table = f.chart()->GetPlot(0)->GetInput();
      const vtkIdType rows = table->GetNumberOfRows();
      return std::pair{table->GetValue(0, 0).ToDouble(), table->GetValue(rows - 1, 0).ToDouble()};
    };
    ChartFigure neff, timing, error;
    buildNeffChart(neff, pf);
    buildTimingChart(timing, pf);
    buildErrorChart(error, {&pf, &dr});
    for (const ChartFigure* f : {&neff, &timing}) {
      const auto [x0, x1] = xRange(*f);
      QVERIFY(std::abs(x0 - (updates.front() - first)) < 1e-6);
      QVERIFY(std::abs(x1 - (updates.back() - first)) < 1e-6);
    }
    QVERIFY(xRange(error).first >= 0.0 && xRange(error).second < 1e3);
    // Relations: the same origin, given by the caller (the run's first event).
    std::vector<TimedPose> trajectory = run.pf->trajectory;
    for (TimedPose& p : trajectory) p.t += kEpoch;
    const double t2 = trajectory.back().t;
    const std::vector<Relation> relations{
        {trajectory.front().t, t2,
         Pose2::between(trajectory.front().pose, trajectory.back().pose)}};
    const RelationSeries series = relationSeries("pf", trajectory, relations, first + kEpoch);
    QCOMPARE(series.t.size(), std::size_t{1});
    QVERIFY(std::abs(series.t[0] - (t2 - kEpoch - first)) < 1e-6);
    QVERIFY(series.translation[0] < 1e-6);
  }
};

QTEST_GUILESS_MAIN(TestCharts)
#include "test_charts.moc"
