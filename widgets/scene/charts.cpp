#include "scene/charts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include "scene/engine_labels.h"
#include "scene/scene_options.h"

namespace pfslam {

struct ChartFigure::Impl {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkContextActor> actor;
  vtkNew<vtkChartXY> chart;
  int fontSize = 16;
};

namespace {

using Column = std::pair<const char*, std::vector<double>>;

vtkSmartPointer<vtkTable> makeTable(const std::vector<Column>& columns) {
  auto table = vtkSmartPointer<vtkTable>::New();
  for (const auto& [name, values] : columns) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    table->AddColumn(a);
  }
  const vtkIdType rows = columns.empty() ? 0 : static_cast<vtkIdType>(columns[0].second.size());
  table->SetNumberOfRows(rows);
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (vtkIdType r = 0; r < rows; ++r)
      table->SetValue(r, static_cast<vtkIdType>(c), columns[c].second[static_cast<std::size_t>(r)]);
  return table;
}

void styleText(vtkTextProperty* text, int size, bool bold = false) {
  text->SetFontSize(size);
  text->SetColor(0.1, 0.1, 0.1);
  text->SetBold(bold);
  text->ItalicOff();
  text->ShadowOff();
}

// Resets the chart and sets its title, axis titles and font sizes.
constexpr const char* kTimeAxis = "time since start (s)";

// The run's first event time, seconds: the earliest first entry of the histories.
double runStart(const std::vector<const RunHistory*>& histories) {
  double t0 = std::numeric_limits<double>::infinity();
  for (const RunHistory* h : histories)
    if (h && !h->entries.empty()) t0 = std::min(t0, h->entries.front().stats.t);
  return std::isfinite(t0) ? t0 : 0.0;
}

void prepare(ChartFigure& figure, const std::string& title, const std::string& xTitle,
             const std::string& yTitle) {
  const int fontSize = figure.fontSize();
  vtkChartXY* chart = figure.chart();
  chart->ClearPlots();
  chart->SetTitle(title);
  styleText(chart->GetTitleProperties(), static_cast<int>(1.2 * fontSize), true);
  for (int axis : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
    vtkAxis* a = chart->GetAxis(axis);
    a->SetTitle(axis == vtkAxis::BOTTOM ? xTitle : yTitle);
    styleText(a->GetTitleProperties(), fontSize);
    styleText(a->GetLabelProperties(), static_cast<int>(0.85 * fontSize));
    a->SetBehavior(vtkAxis::AUTO);
    a->GetGridPen()->SetColorF(0.85, 0.85, 0.85);
  }
  chart->SetShowLegend(false);
  styleText(chart->GetLegend()->GetLabelProperties(), static_cast<int>(0.85 * fontSize));
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
}

vtkPlot* addLine(vtkChartXY* chart, vtkTable* table, int yColumn, const Rgb& colour,
                 float width = 2.0f) {
  // One sample cannot make a line (vtkContext2D refuses, with an error): show a marker.
  vtkPlot* line = chart->AddPlot(table->GetNumberOfRows() < 2 ? vtkChart::POINTS : vtkChart::LINE);
  line->SetInputData(table, 0, yColumn);
  line->SetColor(colour[0], colour[1], colour[2]);
  line->SetWidth(width);
  return line;
}

void fixAxis(vtkChartXY* chart, int axis, double lo, double hi) {
  vtkAxis* a = chart->GetAxis(axis);
  a->SetBehavior(vtkAxis::FIXED);
  a->SetRange(lo, hi);
}

Rgb engineColour(const std::string& engine, std::size_t index) {
  const ScenePalette palette;
  if (engine == "dr") return palette.drTrajectory;
  if (engine == "pf" || engine == "rbpf") return palette.pfTrajectory;
  static constexpr Rgb kOthers[] = {{0.17, 0.63, 0.17}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}};
  return kOthers[index % 3];
}

}  // namespace

ChartFigure::ChartFigure() : impl_(std::make_unique<Impl>()) {
  impl_->renderer->SetBackground(1.0, 1.0, 1.0);
  impl_->actor->GetScene()->AddItem(impl_->chart);
  impl_->renderer->AddActor(impl_->actor);
}

ChartFigure::~ChartFigure() = default;

vtkRenderer* ChartFigure::renderer() const {
  return impl_->renderer;
}
vtkChartXY* ChartFigure::chart() const {
  return impl_->chart;
}
void ChartFigure::setFontSize(int pixels) {
  impl_->fontSize = pixels;
}
int ChartFigure::fontSize() const {
  return impl_->fontSize;
}

void buildNeffChart(ChartFigure& figure, const RunHistory& history) {
  std::vector<double> t, neff, tResampled, neffResampled;
  double n = static_cast<double>(history.particleCount);
  const double t0 = runStart({&history});
  for (const RunHistoryEntry& e : history.entries) {
    if (!e.stats.updated) continue;
    t.push_back(e.stats.t - t0);
    neff.push_back(e.stats.neff);
    n = std::max(n, e.stats.neff);
    if (e.stats.resampled) {
      tResampled.push_back(e.stats.t - t0);
      neffResampled.push_back(e.stats.neff);
    }
  }
  prepare(figure, "Effective sample size", kTimeAxis, "N_eff (particles)");
  vtkChartXY* chart = figure.chart();
  const Rgb pf = ScenePalette{}.pfTrajectory;
  vtkSmartPointer<vtkTable> line = makeTable({{"t", t}, {"N_eff", neff}});
  addLine(chart, line, 1, {0.12, 0.47, 0.71});
  if (!tResampled.empty()) {
    vtkSmartPointer<vtkTable> marks = makeTable({{"t", tResampled}, {"resampled", neffResampled}});
    vtkPlot* points = chart->AddPlot(vtkChart::POINTS);
    points->SetInputData(marks, 0, 1);
    points->SetColor(pf[0], pf[1], pf[2]);
    vtkPlotPoints::SafeDownCast(points)->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    vtkPlotPoints::SafeDownCast(points)->SetMarkerSize(7.0f);
  }
  chart->SetShowLegend(true);
  if (n > 0.0) fixAxis(chart, vtkAxis::LEFT, 0.0, 1.05 * n);
}

void buildWeightHistogram(ChartFigure& figure, const Snapshot& snapshot, int bins) {
  bins = std::max(bins, 1);
  const double n = static_cast<double>(snapshot.weights.size());
  double hi = 0.0;
  for (double w : snapshot.weights) hi = std::max(hi, w * n);
  if (hi <= 0.0) hi = 1.0;
  std::vector<double> centre(static_cast<std::size_t>(bins)),
      count(static_cast<std::size_t>(bins), 0.0);
  const double width = hi / bins;
  for (int b = 0; b < bins; ++b) centre[static_cast<std::size_t>(b)] = (b + 0.5) * width;
  for (double w : snapshot.weights) {
    const int b = std::min(bins - 1, static_cast<int>(w * n / width));
    count[static_cast<std::size_t>(b)] += 1.0;
  }
  prepare(figure, "Particle weights", "weight \xC3\x97 N (1 = mean)", "particles");
  vtkSmartPointer<vtkTable> table = makeTable({{"weight", centre}, {"particles", count}});
  vtkPlot* bars = figure.chart()->AddPlot(vtkChart::BAR);
  bars->SetInputData(table, 0, 1);
  bars->SetColor(0.13, 0.57, 0.55);
  figure.chart()->SetBarWidthFraction(0.9f);
  fixAxis(figure.chart(), vtkAxis::BOTTOM, 0.0, hi);
}

void buildTimingChart(ChartFigure& figure, const RunHistory& history) {
  // One row per scan update: the phases' times summed since the previous update.
  std::vector<double> t, predict, update, map, resample, texture, total;
  double sums[5] = {0, 0, 0, 0, 0};
  const double t0 = runStart({&history});
  const bool anyUpdate = std::any_of(history.entries.begin(), history.entries.end(),
                                     [](const RunHistoryEntry& e) { return e.stats.updated; });
  for (const RunHistoryEntry& e : history.entries) {
    const StepStats& s = e.stats;
    const double phase[5] = {s.predictMs, s.updateMs, s.mapMs, s.resampleMs, s.textureMs};
    for (int i = 0; i < 5; ++i) sums[i] += phase[i];
    if (anyUpdate && !s.updated) continue;
    t.push_back(s.t - t0);
    predict.push_back(sums[0]);
    update.push_back(sums[1]);
    map.push_back(sums[2]);
    resample.push_back(sums[3]);
    texture.push_back(sums[4]);
    total.push_back(sums[0] + sums[1] + sums[2] + sums[3] + sums[4]);
    std::fill(std::begin(sums), std::end(sums), 0.0);
  }
  prepare(figure, "Time per scan", kTimeAxis, "wall time (ms)");
  vtkSmartPointer<vtkTable> table = makeTable({{"t", t},
                                               {"predict", predict},
                                               {"scan match", update},
                                               {"map update", map},
                                               {"resample", resample},
                                               {"texture", texture},
                                               {"total", total}});
  static constexpr Rgb kColours[] = {{0.12, 0.47, 0.71},
                                     {1.0, 0.5, 0.05},
                                     {0.17, 0.63, 0.17},
                                     {0.84, 0.15, 0.16},
                                     {0.58, 0.40, 0.74}};
  for (int c = 0; c < 5; ++c) addLine(figure.chart(), table, c + 1, kColours[c], 1.5f);
  addLine(figure.chart(), table, 6, {0.1, 0.1, 0.1}, 2.5f);
  figure.chart()->SetShowLegend(true);
}

void buildErrorChart(ChartFigure& figure, const std::vector<const RunHistory*>& histories) {
  prepare(figure, "Position error against ground truth", kTimeAxis, "position error (m)");
  std::size_t index = 0;
  const double t0 = runStart(histories);
  for (const RunHistory* h : histories) {
    if (!h || !h->hasErrors()) continue;
    std::vector<double> t, err;
    for (const RunHistoryEntry& e : h->entries) {
      if (!std::isfinite(e.positionError)) continue;
      t.push_back(e.stats.t - t0);
      err.push_back(e.positionError);
    }
    const std::string label = engineLabel(h->engine);
    vtkSmartPointer<vtkTable> table = makeTable({{"t", t}, {label.c_str(), err}});
    addLine(figure.chart(), table, 1, engineColour(h->engine, index++));
  }
  figure.chart()->SetShowLegend(index > 0);
}

RelationSeries relationSeries(const std::string& engine, const std::vector<TimedPose>& trajectory,
                              const std::vector<Relation>& relations, double timeOrigin) {
  RelationSeries series;
  series.engine = engine;
  series.summary = evaluateRelations(trajectory, relations);
  if (trajectory.empty()) return series;
  const double last = trajectory.back().t;
  for (const Relation& r : relations) {
    if (std::max(r.t1, r.t2) > last + 1e-3) continue;  // not reached yet
    // One relation at a time through eval's metric (same matching and error).
    const RelationsError e = evaluateRelations(trajectory, std::vector<Relation>{r});
    if (e.scored == 0) continue;
    series.t.push_back(std::max(r.t1, r.t2) - timeOrigin);
    series.translation.push_back(e.translation.mean);
  }
  return series;
}

void buildRelationsChart(ChartFigure& figure, const std::vector<RelationSeries>& series) {
  prepare(figure, "Relations error (K\xC3\xBCmmerle 2009)", kTimeAxis, "translational error (m)");
  std::size_t index = 0;
  for (const RelationSeries& s : series) {
    if (s.t.empty()) continue;
    const std::string label = engineLabel(s.engine);
    vtkSmartPointer<vtkTable> table = makeTable({{"t", s.t}, {label.c_str(), s.translation}});
    vtkPlot* points = figure.chart()->AddPlot(vtkChart::POINTS);
    points->SetInputData(table, 0, 1);
    const Rgb colour = engineColour(s.engine, index++);
    points->SetColor(colour[0], colour[1], colour[2]);
    vtkPlotPoints::SafeDownCast(points)->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    vtkPlotPoints::SafeDownCast(points)->SetMarkerSize(4.0f);
  }
  figure.chart()->SetShowLegend(index > 0);
}

}  // namespace pfslam
