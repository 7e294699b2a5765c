// Run charts rendered offscreen: the N_eff line and resampling marks, histogram bars,
// timing lines and error lines appear in their colours where the data puts them; long
// series are decimated to the pixel columns (envelope kept); the log error axis lifts a
// centimetre error off the axis beside metres of drift; the time cursor cuts the series
// and maps pixels back to times; the legend lists only series drawn (issue 15, 5 and 6);
// the x-axis title of a 600 × 400 export is drawn once, whole (no sliver of it below);
// rbpf's adaptive odometry-prior scale shares the N_eff chart on its right axis.
#include <QtTest>

#include <cstdlib>
#include <set>

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkPlot.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include "scene/charts.h"
#include "scene/figure_export.h"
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
    buildNeffChart(chart, run.primaryHistory);
    const cv::Mat image = renderToImage(chart, 600, 400);
    // The line covers most of the plot width; the red marks appear at the resamplings.
    QVERIFY(columnsWith(image, {0.12, 0.47, 0.71}) > 300);
    // One thin tick of the rug per resampling step (the steps are > 1 pixel apart here).
    const int marks = columnsWith(image, ScenePalette{}.pfTrajectory, 80);  // 1 px, smoothed
    const auto resamplings =
        std::count_if(run.primaryHistory.entries.begin(), run.primaryHistory.entries.end(),
                      [](const auto& e) { return e.stats.resampled; });
    QVERIFY2(marks >= 0.8 * resamplings,
             qPrintable(QString("%1 tick columns for %2 resamplings").arg(marks).arg(resamplings)));
    ChartFigure none;  // a history without resampling: no red marks
    RunHistory flat = run.primaryHistory;
    for (auto& e : flat.entries) e.stats.resampled = false;
    buildNeffChart(none, flat);
    QCOMPARE(columnsWith(renderToImage(none, 600, 400), ScenePalette{}.pfTrajectory, 10), 0);
  }

  void histogramBarsAreDrawn() {
    const RoomRun run = makeRoomRun();
    ChartFigure chart;
    buildWeightHistogram(chart, *run.primary, 20);
    const cv::Mat image = renderToImage(chart, 600, 400);
    QVERIFY(columnsWith(image, {0.13, 0.57, 0.55}, 15) > 100);
  }

  void timingAndErrorCharts() {
    const RoomRun run = makeRoomRun();
    ChartFigure timing;
    buildTimingChart(timing, run.primaryHistory);
    const cv::Mat t = renderToImage(timing, 600, 400);
    QVERIFY(columnsWith(t, {1.0, 0.5, 0.05}) > 300);  // scan matching line (orange)
    ChartFigure error;
    buildErrorChart(error, {&run.primaryHistory, &run.comparedHistory});
    const cv::Mat e = renderToImage(error, 600, 400);
    QVERIFY(columnsWith(e, ScenePalette{}.pfTrajectory) > 300);
    QVERIFY(columnsWith(e, ScenePalette{}.drTrajectory) > 300);
  }

  void xAxisTitleIsDrawnOnceAndWhole() {
    // The exports render with 8 samples per pixel. The ink rows under the plot, across the
    // middle third of the width (tick labels, then the axis title), end with the title: a
    // run of rows as tall as text, clear of the image's foot; a run of one or two rows
    // under it is a sliver of the title drawn again (it was, at the default 16 px text).
    const RoomRun run = makeRoomRun();
    for (int font : {12, 14, 16, 20}) {
      ChartFigure error;
      error.setFontSize(font);
      buildErrorChart(error, {&run.primaryHistory, &run.comparedHistory});
      const cv::Mat image = renderToImage(error, 600, 400);
      auto inked = [&](int row) {
        for (int c = image.cols / 3; c < 2 * image.cols / 3; ++c) {
          const cv::Vec3b p = image.at<cv::Vec3b>(row, c);
          if (p[0] + p[1] + p[2] < 3 * 230) return true;
        }
        return false;
      };
      int last = image.rows - 1;
      while (last > 0 && !inked(last)) --last;
      int first = last;
      while (first > 0 && inked(first - 1)) --first;
      const QString where = QString("%1 px text: the lowest ink rows are %2..%3 of %4")
                                .arg(font)
                                .arg(first)
                                .arg(last)
                                .arg(image.rows);
      QVERIFY2(last - first + 1 >= font / 2, qPrintable(where));
      QVERIFY2(last < image.rows - 2, qPrintable(where));
    }
  }

  void timeAxesCountFromTheRunStart() {
    // CARMEN-like stamps (Unix time): every chart's x values start near 0, not 9.8e8.
    const RoomRun run = makeRoomRun();
    RunHistory pf = run.primaryHistory, dr = run.comparedHistory;
    constexpr double kEpoch = 9.8e8;
    for (RunHistory* h : {&pf, &dr})
      for (auto& e : h->entries) e.stats.t += kEpoch;
    const double first = run.primaryHistory.entries.front().stats.t;
    std::vector<double> updates;  // times of the scan updates, where both charts have rows
    for (const auto& e : run.primaryHistory.entries)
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
    std::vector<TimedPose> trajectory = run.primary->trajectory;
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
  void decimationKeepsTheEnvelope() {
    std::vector<double> t, y;
    for (int i = 0; i < 9000; ++i) {
      t.push_back(0.1 * i);
      y.push_back(50.0 + 40.0 * std::sin(0.01 * i) + (i == 4321 ? 500.0 : 0.0));
    }
    const double lo = *std::min_element(y.begin(), y.end());
    decimateMinMax(t, y, 300);
    QVERIFY(t.size() <= 600 && t.size() >= 300);
    QCOMPARE(t.size(), y.size());
    QVERIFY(std::is_sorted(t.begin(), t.end()));
    QCOMPARE(*std::max_element(y.begin(), y.end()), 50.0 + 40.0 * std::sin(43.21) + 500.0);
    QCOMPARE(*std::min_element(y.begin(), y.end()), lo);
    std::vector<double> shortT{0, 1, 2}, shortY{3, 1, 2};
    decimateMinMax(shortT, shortY, 300);  // short series: unchanged
    QCOMPARE(shortY, (std::vector<double>{3, 1, 2}));
  }

  void adaptivePriorScaleIsDrawnOnTheNeffChartsRightAxis() {
    RunHistory history{"rbpf", 30, {}};
    for (int i = 0; i < 400; ++i) {
      StepStats s;
      s.step = static_cast<std::size_t>(i);
      s.t = 100.0 + 0.5 * i;
      s.updated = true;
      s.neff = 25.0;
      s.priorScale = i < 200 ? 1.0 : 2.0;  // odometry proves better halfway through
      s.offsetVariance = i < 200 ? 0.1 : 0.01;
      history.add(s);
    }
    ChartFigure chart;
    buildNeffChart(chart, history);
    vtkChartXY* xy = chart.chart();
    QCOMPARE(xy->GetNumberOfPlots(), vtkIdType{2});  // N_eff, the scale (no resampling)
    vtkPlot* scale = xy->GetPlot(1);
    QCOMPARE(xy->GetPlotCorner(scale), 1);  // bottom and right axes
    QCOMPARE(scale->GetInput()->GetValue(0, 1).ToDouble(), 1.0);
    QCOMPARE(xy->GetAxis(vtkAxis::RIGHT)->GetMaximum(), 3.0);  // 1.5 × the largest scale
    QVERIFY(std::string(xy->GetAxis(vtkAxis::RIGHT)->GetTitle()).find("odometry prior") == 0);
    const cv::Mat image = renderToImage(chart, 600, 400);
    QVERIFY(columnsWith(image, {0.90, 0.45, 0.05}) > 300);  // the scale's line is visible
    // Engines without the adaptive prior report NaN: no right-axis line.
    for (RunHistoryEntry& e : history.entries) e.stats.priorScale = std::nan("");
    buildNeffChart(chart, history);
    QCOMPARE(xy->GetNumberOfPlots(), vtkIdType{1});
  }

  void longNeffSeriesIsDecimatedWithARug() {
    RunHistory history{"pf", 100, {}};
    for (int i = 0; i < 9000; ++i) {
      StepStats s;
      s.step = static_cast<std::size_t>(i);
      s.t = 0.1 * i;
      s.updated = true;
      s.neff = 20.0 + (i % 7) * 10.0;
      s.resampled = i % 3 == 0;  // 3,000 resampling steps
      history.add(s, std::nan(""), std::nan(""));
    }
    ChartFigure chart;
    chart.setPlotColumns(500);
    buildNeffChart(chart, history);
    QCOMPARE(chart.chart()->GetNumberOfPlots(), vtkIdType{2});
    QVERIFY(chart.chart()->GetPlot(0)->GetInput()->GetNumberOfRows() <= 1000);
    // The rug: one tick (two points) per pixel column at most.
    QVERIFY(chart.chart()->GetPlot(1)->GetInput()->GetNumberOfRows() <= 2 * 501);
    const cv::Mat image = renderToImage(chart, 600, 400);
    QVERIFY(columnsWith(image, {0.12, 0.47, 0.71}) > 300);  // the curve is visible
  }

  void logErrorAxisLiftsTheFilterOffTheAxis() {
    // Intel-like: the filter within 2.5 cm, dead reckoning drifting to 75 m.
    RunHistory pf{"rbpf", 30, {}}, dr{"dr", 1, {}};
    for (int i = 0; i < 400; ++i) {
      StepStats s;
      s.t = 1.0 * i;
      s.updated = true;
      pf.add(s, 0.02 + 0.005 * std::sin(0.1 * i), 0.0);
      dr.add(s, 75.0 * i / 399.0, 0.0);
    }
    // Pixels of the filter's line in the plot body (below the legend, above the axis).
    auto pfPixelsInPlotBody = [&](bool log) {
      ChartFigure chart;
      chart.setLogScaleY(log);
      buildErrorChart(chart, {&pf, &dr});
      const cv::Mat image = renderToImage(chart, 600, 400);
      int n = 0;
      for (int r = 80; r < 300; ++r)
        for (int c = 0; c < image.cols; ++c)
          n += colourDistance(image.at<cv::Vec3b>(r, c), ScenePalette{}.pfTrajectory) <= 40;
      return n;
    };
    // Log: the axis is labelled in decades (0.001: dead reckoning starts at 0 … 100).
    auto decades = [&](bool log) {
      ChartFigure chart;
      chart.setLogScaleY(log);
      buildErrorChart(chart, {&pf, &dr});
      renderToImage(chart, 600, 400);  // the axes are laid out as the chart draws
      vtkAxis* axis = chart.chart()->GetAxis(vtkAxis::LEFT);
      QStringList labels;
      for (vtkIdType i = 0; i < axis->GetTickLabels()->GetNumberOfValues(); ++i)
        labels << QString::fromStdString(axis->GetTickLabels()->GetValue(i));
      return labels;
    };
    QVERIFY(!decades(false).contains("0.01"));
    QCOMPARE(decades(true), (QStringList{"0.001", "0.01", "0.1", "1", "10", "100"}));
    // Linear: 2.5 cm of 75 m lies on the axis; log: about 30 % of the way up the plot.
    const int linear = pfPixelsInPlotBody(false), logarithmic = pfPixelsInPlotBody(true);
    QVERIFY2(linear < 20 && logarithmic > 300,
             qPrintable(QString("pf line pixels: linear %1, log %2").arg(linear).arg(logarithmic)));
  }

  void logAxisPlacesRelationPointsAtTheirValues() {
    // Points (one per relation) on the log axis sit at log10 of their error: 2 cm below
    // the 0.1 tick, 30 m above the 10 tick (vtkAxis' own log scale drew both at 1).
    RelationSeries rbpf{"rbpf", {10.0, 20.0}, {0.02, 0.03}, {}, 0.0};
    RelationSeries dr{"dr", {10.0, 20.0}, {5.0, 30.0}, {}, 0.0};
    ChartFigure chart;
    chart.setLogScaleY(true);
    buildRelationsChart(chart, {rbpf, dr});
    vtkTable* table = chart.chart()->GetPlot(0)->GetInput();
    QVERIFY(std::abs(table->GetValue(0, 1).ToDouble() - std::log10(0.02)) < 1e-12);
    vtkTable* drTable = chart.chart()->GetPlot(1)->GetInput();
    QVERIFY(std::abs(drTable->GetValue(1, 1).ToDouble() - std::log10(30.0)) < 1e-12);
    vtkAxis* axis = chart.chart()->GetAxis(vtkAxis::LEFT);
    QCOMPARE(axis->GetMinimum(), -2.0);
    QCOMPARE(axis->GetMaximum(), 2.0);
  }

  void perSeriesAxesGiveEachMagnitudeItsOwnAxis() {
    // Intel-like again: in ErrorAxes::PerSeries the filter (≤ 2.5 cm) fills the left
    // axis and dead reckoning (to 75 m) the right one.
    RunHistory pf{"rbpf", 30, {}}, dr{"dr", 1, {}};
    for (int i = 0; i < 400; ++i) {
      StepStats s;
      s.t = 1.0 * i;
      s.updated = true;
      pf.add(s, 0.02 + 0.005 * std::sin(0.1 * i), 0.0);
      dr.add(s, 75.0 * i / 399.0, 0.0);
    }
    ChartFigure chart;
    chart.setErrorAxes(ErrorAxes::PerSeries);
    buildErrorChart(chart, {&pf, &dr});
    const cv::Mat image = renderToImage(chart, 600, 400);
    if (const char* out = std::getenv("PFSLAM_SCREENS_DIR"))
      writePng(image, std::filesystem::path(out) / "error_per_series.png");
    vtkAxis* left = chart.chart()->GetAxis(vtkAxis::LEFT);
    vtkAxis* right = chart.chart()->GetAxis(vtkAxis::RIGHT);
    QVERIFY(!left->GetLogScaleActive());
    QVERIFY2(std::abs(left->GetMaximum() - 1.05 * 0.025) < 1e-3,
             qPrintable(QString::number(left->GetMaximum())));
    QVERIFY2(std::abs(right->GetMaximum() - 1.05 * 75.0) < 0.5,
             qPrintable(QString::number(right->GetMaximum())));
    QVERIFY(right->GetVisible());
    QCOMPARE(QString(left->GetTitle().c_str()), QString("Rao-Blackwellized PF (m)"));
    // The filter's wiggle spans the left axis: its pixels cover many rows of the plot.
    std::set<int> rows;
    for (int r = 0; r < image.rows; ++r)
      for (int c = 0; c < image.cols; ++c)
        if (colourDistance(image.at<cv::Vec3b>(r, c), ScenePalette{}.pfTrajectory) <= 40)
          rows.insert(r);
    QVERIFY2(rows.size() > 100, qPrintable(QString("pf rows %1").arg(rows.size())));
    // Grouping: like magnitudes share an axis.
    std::vector<ErrorLine> lines = {{"a", {}, {0}, {0.02}},
                                    {"b", {}, {0}, {0.03}},
                                    {"c", {}, {0}, {40.0}},
                                    {"d", {}, {0}, {60.0}}};
    QCOMPARE(rightAxisGroups(lines), (std::vector<bool>{false, false, true, true}));
    QCOMPARE(rightAxisGroups({lines[0]}), (std::vector<bool>{false}));
  }

  void timeCursorCutsTheSeriesAndMapsPixelsToTimes() {
    const RoomRun run = makeRoomRun();
    const double t0 = run.primaryHistory.entries.front().stats.t;
    const double cursor = t0 + 40.0;  // seconds into the run
    ChartFigure chart;
    chart.setTimeCursor(cursor);
    buildNeffChart(chart, run.primaryHistory);
    QCOMPARE(chart.timeOrigin(), t0);
    vtkTable* line = chart.chart()->GetPlot(0)->GetInput();
    QVERIFY(line->GetValue(line->GetNumberOfRows() - 1, 0).ToDouble() <= 40.0 + 1e-9);
    // The cursor: the last plot, a vertical line at 40 s, not in the legend.
    vtkPlot* marker = chart.chart()->GetPlot(chart.chart()->GetNumberOfPlots() - 1);
    QCOMPARE(marker->GetInput()->GetValue(0, 0).ToDouble(), 40.0);
    QVERIFY(!marker->GetLegendVisibility());
    renderToImage(chart, 600, 400);  // lays the axes out
    vtkAxis* axis = chart.chart()->GetAxis(vtkAxis::BOTTOM);
    QVERIFY(std::abs(chart.timeAt(axis->GetPoint1()[0]) - (t0 + axis->GetMinimum())) < 1e-6);
    QVERIFY(std::abs(chart.timeAt(axis->GetPoint2()[0]) - (t0 + axis->GetMaximum())) < 1e-6);
    const double mid = 0.5 * (axis->GetPoint1()[0] + axis->GetPoint2()[0]);
    QVERIFY(std::abs(chart.timeAt(mid) - (t0 + 0.5 * (axis->GetMinimum() + axis->GetMaximum()))) <
            1e-6);
  }

  void legendListsOnlySeriesDrawn() {
    const RoomRun run = makeRoomRun();  // no images: the texture phase never takes time
    ChartFigure timing;
    buildTimingChart(timing, run.primaryHistory);
    QStringList labels;
    for (vtkIdType i = 0; i < timing.chart()->GetNumberOfPlots(); ++i)
      labels << QString::fromStdString(timing.chart()->GetPlot(i)->GetLabel());
    QVERIFY(!labels.contains("texture"));
    QVERIFY(labels.contains("total"));
    // Titles start with their tab's name in the Plots panel.
    QVERIFY(QString::fromStdString(timing.chart()->GetTitle()).startsWith("Time per step"));
    ChartFigure neff;
    buildNeffChart(neff, run.primaryHistory);
    QVERIFY(QString::fromStdString(neff.chart()->GetTitle()).startsWith("N_eff"));
  }
};

QTEST_GUILESS_MAIN(TestCharts)
#include "test_charts.moc"
