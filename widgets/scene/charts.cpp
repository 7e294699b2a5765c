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
#include <vtkPlotLine.h>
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
  bool logY = false;
  int columns = 0;
  double cursor = std::numeric_limits<double>::quiet_NaN();
  double origin = std::numeric_limits<double>::quiet_NaN();  // NaN: not a time chart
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
  figure.setTimeOrigin(std::numeric_limits<double>::quiet_NaN());
  chart->SetTitle(title);
  styleText(chart->GetTitleProperties(), static_cast<int>(1.2 * fontSize), true);
  for (int axis : {vtkAxis::BOTTOM, vtkAxis::LEFT}) {
    vtkAxis* a = chart->GetAxis(axis);
    a->SetTitle(axis == vtkAxis::BOTTOM ? xTitle : yTitle);
    styleText(a->GetTitleProperties(), fontSize);
    styleText(a->GetLabelProperties(), static_cast<int>(0.85 * fontSize));
    a->SetBehavior(vtkAxis::AUTO);
    a->SetLogScale(false);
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

// Whether a sample at time t (the dataset's clock, seconds) is drawn: up to the cursor.
bool beforeCursor(const ChartFigure& figure, double t) {
  const double c = figure.timeCursor();
  return !std::isfinite(c) || t <= c + 1e-9;
}

// The time cursor from y = lo to y = hi (data units), kept out of the legend; the
// chart's time axis counts from t0 (seconds).
void addTimeCursor(ChartFigure& figure, double t0, double lo, double hi) {
  const double c = figure.timeCursor() - t0;
  if (!std::isfinite(c) || !(hi > lo)) return;
  vtkSmartPointer<vtkTable> table = makeTable({{"t", {c, c}}, {"cursor", {lo, hi}}});
  vtkPlot* line = figure.chart()->AddPlot(vtkChart::LINE);
  line->SetInputData(table, 0, 1);
  line->SetColor(0.35, 0.35, 0.35);
  line->SetWidth(1.5f);
  line->SetLegendVisibility(false);
}

// Error charts: the y axis in metres, logarithmic when the figure asks for it (values
// floored at kLogFloor so that a zero error stays on the axis).
void applyErrorAxis(ChartFigure& figure, std::vector<double>& values) {
  if (!figure.logScaleY()) return;
  for (double& v : values) v = std::max(v, ChartFigure::kLogFloor);
  figure.chart()->GetAxis(vtkAxis::LEFT)->SetLogScale(true);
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
void ChartFigure::setLogScaleY(bool on) {
  impl_->logY = on;
}
bool ChartFigure::logScaleY() const {
  return impl_->logY;
}
void ChartFigure::setPlotColumns(int columns) {
  impl_->columns = std::max(columns, 0);
}
int ChartFigure::plotColumns() const {
  return impl_->columns;
}
void ChartFigure::setTimeCursor(double t) {
  impl_->cursor = t;
}
double ChartFigure::timeCursor() const {
  return impl_->cursor;
}
double ChartFigure::timeOrigin() const {
  return impl_->origin;
}
void ChartFigure::setTimeOrigin(double t0) {
  impl_->origin = t0;
}
double ChartFigure::timeAt(double x) const {
  vtkAxis* axis = impl_->chart->GetAxis(vtkAxis::BOTTOM);
  const float x1 = axis->GetPoint1()[0], x2 = axis->GetPoint2()[0];
  if (!std::isfinite(impl_->origin) || !(x2 > x1)) return std::numeric_limits<double>::quiet_NaN();
  const double u = std::clamp((x - x1) / (x2 - x1), 0.0, 1.0);
  return impl_->origin + axis->GetMinimum() + u * (axis->GetMaximum() - axis->GetMinimum());
}

void decimateMinMax(std::vector<double>& t, std::vector<double>& y, int columns) {
  if (columns <= 0 || t.size() != y.size() || t.size() <= 2 * static_cast<std::size_t>(columns))
    return;
  const double t0 = t.front(), span = t.back() - t.front();
  if (!(span > 0.0)) return;
  std::vector<double> outT, outY;
  outT.reserve(2 * static_cast<std::size_t>(columns) + 2);
  outY.reserve(outT.capacity());
  std::size_t i = 0;
  while (i < t.size()) {
    const int column = std::min(columns - 1, static_cast<int>((t[i] - t0) / span * columns));
    std::size_t lo = i, hi = i, j = i;
    for (; j < t.size(); ++j) {
      if (std::min(columns - 1, static_cast<int>((t[j] - t0) / span * columns)) != column) break;
      if (y[j] < y[lo]) lo = j;
      if (y[j] > y[hi]) hi = j;
    }
    for (std::size_t k : {std::min(lo, hi), std::max(lo, hi)}) {
      if (!outT.empty() && outT.back() == t[k] && outY.back() == y[k]) continue;
      outT.push_back(t[k]);
      outY.push_back(y[k]);
    }
    i = j;
  }
  t = std::move(outT);
  y = std::move(outY);
}

void buildNeffChart(ChartFigure& figure, const RunHistory& history) {
  std::vector<double> t, neff, tResampled, tRug, yRug;
  double n = static_cast<double>(history.particleCount);
  const double t0 = runStart({&history});
  for (const RunHistoryEntry& e : history.entries) {
    if (!e.stats.updated || !beforeCursor(figure, e.stats.t)) continue;
    t.push_back(e.stats.t - t0);
    neff.push_back(e.stats.neff);
    n = std::max(n, e.stats.neff);
    if (e.stats.resampled) tResampled.push_back(e.stats.t - t0);
  }
  // Thousands of samples and resampling steps: the curve as its per-pixel-column
  // envelope, the resampling steps as a rug of short ticks at the bottom (one per column).
  const int columns = figure.plotColumns();
  const double tFirst = t.empty() ? 0.0 : t.front(), tSpan = t.empty() ? 0.0 : t.back() - tFirst;
  decimateMinMax(t, neff, columns);
  const double rugTop = 0.04 * n;
  int lastColumn = -1;
  for (double tr : tResampled) {
    const int column =
        columns > 0 && tSpan > 0.0 ? static_cast<int>((tr - tFirst) / tSpan * columns) : -2;
    if (column >= 0 && column == lastColumn) continue;
    lastColumn = column;
    tRug.insert(tRug.end(), {tr, tr});
    yRug.insert(yRug.end(), {0.0, rugTop});
  }
  prepare(figure, "N_eff \xE2\x80\x94 effective sample size", kTimeAxis, "N_eff (particles)");
  figure.setTimeOrigin(t0);
  vtkChartXY* chart = figure.chart();
  const Rgb pf = ScenePalette{}.pfTrajectory;
  vtkSmartPointer<vtkTable> line = makeTable({{"t", t}, {"N_eff", neff}});
  addLine(chart, line, 1, {0.12, 0.47, 0.71});
  if (!tRug.empty()) {
    vtkSmartPointer<vtkTable> marks = makeTable({{"t", tRug}, {"resampled", yRug}});
    auto* rug = vtkPlotLine::SafeDownCast(chart->AddPlot(vtkChart::LINE));
    rug->SetInputData(marks, 0, 1);
    rug->SetPolyLine(false);  // pairs of points: one tick per resampling step
    rug->SetColor(pf[0], pf[1], pf[2]);
    rug->SetWidth(1.0f);
  }
  chart->SetShowLegend(!t.empty());
  if (n > 0.0) fixAxis(chart, vtkAxis::LEFT, 0.0, 1.05 * n);
  if (!t.empty()) addTimeCursor(figure, t0, 0.0, 1.05 * n);  // no data: no time axis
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
  prepare(figure, "Weights \xE2\x80\x94 particle weights of the step shown",
          "weight \xC3\x97 N (1 = mean)", "particles");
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
    if (!beforeCursor(figure, s.t)) break;
    t.push_back(s.t - t0);
    predict.push_back(sums[0]);
    update.push_back(sums[1]);
    map.push_back(sums[2]);
    resample.push_back(sums[3]);
    texture.push_back(sums[4]);
    total.push_back(sums[0] + sums[1] + sums[2] + sums[3] + sums[4]);
    std::fill(std::begin(sums), std::end(sums), 0.0);
  }
  prepare(figure, "Time per step \xE2\x80\x94 wall time by phase", kTimeAxis, "wall time (ms)");
  figure.setTimeOrigin(t0);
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
  // Only the phases that took time are drawn (and listed in the legend): no texture
  // line for a run without images.
  const std::vector<double>* phases[5] = {&predict, &update, &map, &resample, &texture};
  for (int c = 0; c < 5; ++c)
    if (std::any_of(phases[c]->begin(), phases[c]->end(), [](double v) { return v > 0.0; }))
      addLine(figure.chart(), table, c + 1, kColours[c], 1.5f);
  addLine(figure.chart(), table, 6, {0.1, 0.1, 0.1}, 2.5f);
  figure.chart()->SetShowLegend(!t.empty());
  const double top = total.empty() ? 0.0 : *std::max_element(total.begin(), total.end());
  if (!t.empty()) addTimeCursor(figure, t0, 0.0, top);
}

void buildErrorChart(ChartFigure& figure, const std::vector<const RunHistory*>& histories) {
  prepare(figure, "Error \xE2\x80\x94 position against ground truth", kTimeAxis,
          "position error (m)");
  std::size_t index = 0;
  const double t0 = runStart(histories);
  figure.setTimeOrigin(t0);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const RunHistory* h : histories) {
    if (!h || !h->hasErrors()) continue;
    std::vector<double> t, err;
    for (const RunHistoryEntry& e : h->entries) {
      if (!std::isfinite(e.positionError) || !beforeCursor(figure, e.stats.t)) continue;
      t.push_back(e.stats.t - t0);
      err.push_back(e.positionError);
    }
    if (t.empty()) continue;
    decimateMinMax(t, err, figure.plotColumns());
    applyErrorAxis(figure, err);
    lo = std::min(lo, *std::min_element(err.begin(), err.end()));
    hi = std::max(hi, *std::max_element(err.begin(), err.end()));
    const std::string label = engineLabel(h->engine);
    vtkSmartPointer<vtkTable> table = makeTable({{"t", t}, {label.c_str(), err}});
    addLine(figure.chart(), table, 1, engineColour(h->engine, index++));
  }
  figure.chart()->SetShowLegend(index > 0);
  if (index > 0) addTimeCursor(figure, t0, figure.logScaleY() ? lo : 0.0, hi);
}

RelationSeries relationSeries(const std::string& engine, const std::vector<TimedPose>& trajectory,
                              const std::vector<Relation>& relations, double timeOrigin) {
  RelationSeries series;
  series.engine = engine;
  series.summary = evaluateRelations(trajectory, relations);
  series.origin = timeOrigin;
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
  prepare(figure, "Error \xE2\x80\x94 relations (K\xC3\xBCmmerle 2009)", kTimeAxis,
          "translational error (m)");
  std::size_t index = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const double origin = series.empty() ? 0.0 : series.front().origin;
  figure.setTimeOrigin(origin);
  for (const RelationSeries& s : series) {
    std::vector<double> t, err;
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      if (!beforeCursor(figure, s.t[i] + s.origin)) continue;
      t.push_back(s.t[i]);
      err.push_back(s.translation[i]);
    }
    if (t.empty()) continue;
    applyErrorAxis(figure, err);
    lo = std::min(lo, *std::min_element(err.begin(), err.end()));
    hi = std::max(hi, *std::max_element(err.begin(), err.end()));
    const std::string label = engineLabel(s.engine);
    vtkSmartPointer<vtkTable> table = makeTable({{"t", t}, {label.c_str(), err}});
    vtkPlot* points = figure.chart()->AddPlot(vtkChart::POINTS);
    points->SetInputData(table, 0, 1);
    const Rgb colour = engineColour(s.engine, index++);
    points->SetColor(colour[0], colour[1], colour[2]);
    vtkPlotPoints::SafeDownCast(points)->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    vtkPlotPoints::SafeDownCast(points)->SetMarkerSize(4.0f);
  }
  figure.chart()->SetShowLegend(index > 0);
  if (index > 0) addTimeCursor(figure, origin, figure.logScaleY() ? lo : 0.0, hi);
}

}  // namespace pfslam
