#include "scene/charts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include "runs/run_capture.h"
#include "scene/engine_labels.h"
#include "scene/scene_options.h"

namespace pfslam {

struct ChartFigure::Impl {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkContextActor> actor;
  vtkNew<vtkChartXY> chart;
  int fontSize = 16;
  ErrorAxes axes = ErrorAxes::Linear;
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

// Titles (the chart's and the axes') get a 1 px frame in the chart's white: VTK draws
// text as a textured quad whose texture repeats, and a multisampled export (8 samples)
// samples the half-covered pixels under the quad's bottom edge past the image, i.e. its
// top row again; where glyphs touch that row (16 px text) a sliver of the x-axis title
// showed under it, a clipped second title at the foot of a 600 × 400 chart. With the
// frame that row is white. (Tick labels keep no frame: 2 px taller labels made VTK drop
// every other tick.)
void styleTitle(vtkTextProperty* text, int size, bool bold = false) {
  styleText(text, size, bold);
  text->FrameOn();
  text->SetFrameColor(1.0, 1.0, 1.0);
  text->SetFrameWidth(1);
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
  styleTitle(chart->GetTitleProperties(), static_cast<int>(1.2 * fontSize), true);
  for (int axis : {vtkAxis::BOTTOM, vtkAxis::LEFT, vtkAxis::RIGHT}) {
    vtkAxis* a = chart->GetAxis(axis);
    a->SetTitle(axis == vtkAxis::BOTTOM ? xTitle : axis == vtkAxis::LEFT ? yTitle : "");
    styleTitle(a->GetTitleProperties(), fontSize);
    styleText(a->GetLabelProperties(), static_cast<int>(0.85 * fontSize));
    a->SetBehavior(vtkAxis::AUTO);
    a->SetLogScale(false);
    a->SetCustomTickPositions(nullptr, nullptr);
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

Rgb engineColour(const std::string& engine, std::size_t index) {
  const ScenePalette palette;
  if (engine == "dr") return palette.drTrajectory;
  if (engine == "pf" || engine == "rbpf") return palette.pfTrajectory;
  static constexpr Rgb kOthers[] = {{0.17, 0.63, 0.17}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}};
  return kOthers[index % 3];
}

// The title of one side's axis: its series' label when it holds one, else the chart's
// y title (the legend marks the right axis' series).
std::string sideTitle(const std::vector<ErrorLine>& lines, const std::vector<bool>& right,
                      bool side, const std::string& yTitle) {
  std::string label;
  int count = 0;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (right[i] == side) label = lines[i].label, ++count;
  return count == 1 ? label + " (m)" : yTitle;
}

// Draws error lines (cut at the time cursor, decimated to the plot's columns) on the
// figure's error axes (ErrorAxes), with the legend and the time cursor.
void drawErrorLines(ChartFigure& figure, std::vector<ErrorLine> lines, double origin) {
  figure.setTimeOrigin(origin);
  std::vector<ErrorLine> drawn;
  for (ErrorLine& line : lines) {
    ErrorLine d{line.label, line.colour, {}, {}, line.points};
    for (std::size_t i = 0; i < line.t.size() && i < line.value.size(); ++i)
      if (std::isfinite(line.value[i]) && beforeCursor(figure, line.t[i] + origin)) {
        d.t.push_back(line.t[i]);
        d.value.push_back(line.value[i]);
      }
    if (d.t.empty()) continue;
    if (!d.points) decimateMinMax(d.t, d.value, figure.plotColumns());
    drawn.push_back(std::move(d));
  }
  const ErrorAxes axes = figure.errorAxes();
  const std::vector<bool> right = axes == ErrorAxes::PerSeries
                                      ? rightAxisGroups(drawn)
                                      : std::vector<bool>(drawn.size(), false);
  vtkChartXY* chart = figure.chart();
  double lo = std::numeric_limits<double>::infinity(), hi[2] = {0.0, 0.0};
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    ErrorLine& d = drawn[i];
    // Log: the values' decimal logarithm on a linear axis labelled in powers of ten
    // (vtkAxis' own log scale misplaces point plots: every value below 1 drew at 1).
    if (axes == ErrorAxes::Log)
      for (double& v : d.value) v = std::log10(std::max(v, ChartFigure::kLogFloor));
    lo = std::min(lo, *std::min_element(d.value.begin(), d.value.end()));
    hi[right[i]] = std::max(hi[right[i]], *std::max_element(d.value.begin(), d.value.end()));
    const std::string label = right[i] ? d.label + " (right axis)" : d.label;
    vtkSmartPointer<vtkTable> table = makeTable({{"t", d.t}, {label.c_str(), d.value}});
    vtkPlot* plot = nullptr;
    if (d.points) {
      plot = chart->AddPlot(vtkChart::POINTS);
      plot->SetInputData(table, 0, 1);
      plot->SetColor(d.colour[0], d.colour[1], d.colour[2]);
      vtkPlotPoints::SafeDownCast(plot)->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      vtkPlotPoints::SafeDownCast(plot)->SetMarkerSize(4.0f);
    } else {
      plot = addLine(chart, table, 1, d.colour);
    }
    if (right[i]) chart->SetPlotCorner(plot, 1);  // bottom and right axes
  }
  if (axes == ErrorAxes::Log && !drawn.empty()) {
    const double first = std::floor(lo), last = std::max(first + 1.0, std::ceil(hi[0]));
    fixAxis(chart, vtkAxis::LEFT, first, last);
    vtkNew<vtkDoubleArray> positions;
    vtkNew<vtkStringArray> labels;
    for (double k = first; k <= last + 1e-9; k += 1.0) {
      positions->InsertNextValue(k);
      char text[32];
      std::snprintf(text, sizeof text, "%g", std::pow(10.0, k));
      labels->InsertNextValue(text);
    }
    chart->GetAxis(vtkAxis::LEFT)->SetCustomTickPositions(positions, labels);
  }
  if (axes == ErrorAxes::PerSeries && !drawn.empty()) {
    const std::string yTitle = chart->GetAxis(vtkAxis::LEFT)->GetTitle();
    fixAxis(chart, vtkAxis::LEFT, 0.0, 1.05 * std::max(hi[0], 1e-6));
    chart->GetAxis(vtkAxis::LEFT)->SetTitle(sideTitle(drawn, right, false, yTitle));
    if (hi[1] > 0.0) {
      fixAxis(chart, vtkAxis::RIGHT, 0.0, 1.05 * hi[1]);
      chart->GetAxis(vtkAxis::RIGHT)->SetTitle(sideTitle(drawn, right, true, yTitle));
    }
  }
  chart->SetShowLegend(!drawn.empty());
  if (!drawn.empty())
    addTimeCursor(figure, origin, axes == ErrorAxes::Log ? lo : 0.0,
                  axes == ErrorAxes::PerSeries ? 1.05 * hi[0] : std::max(hi[0], hi[1]));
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
  impl_->axes = on ? ErrorAxes::Log : ErrorAxes::Linear;
}
bool ChartFigure::logScaleY() const {
  return impl_->axes == ErrorAxes::Log;
}
void ChartFigure::setErrorAxes(ErrorAxes axes) {
  impl_->axes = axes;
}
ErrorAxes ChartFigure::errorAxes() const {
  return impl_->axes;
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

constexpr Rgb kPriorScaleColour{0.90, 0.45, 0.05};  // orange, apart from N_eff's blue

// rbpf's adaptive odometry-prior scale (StepStats::priorScale) over time on the right
// axis, from 0: flat at 1 while odometry is trusted as its model says.
void addPriorScaleLine(ChartFigure& figure, const RunHistory& history, double t0) {
  std::vector<double> t, scale;
  for (const RunHistoryEntry& e : history.entries) {
    if (!e.stats.updated || !std::isfinite(e.stats.priorScale) || !beforeCursor(figure, e.stats.t))
      continue;
    t.push_back(e.stats.t - t0);
    scale.push_back(e.stats.priorScale);
  }
  if (t.empty()) return;
  const double top = *std::max_element(scale.begin(), scale.end());
  decimateMinMax(t, scale, figure.plotColumns());
  vtkChartXY* chart = figure.chart();
  vtkSmartPointer<vtkTable> table =
      makeTable({{"t", t}, {"odometry prior scale (right axis)", scale}});
  chart->SetPlotCorner(addLine(chart, table, 1, kPriorScaleColour), 1);  // bottom, right
  // Headroom: the line at its top stays clear of the legend (top right) and of N_eff.
  fixAxis(chart, vtkAxis::RIGHT, 0.0, 1.5 * std::max(top, 1.0));
  chart->GetAxis(vtkAxis::RIGHT)->SetTitle("odometry prior scale (\xC3\x97)");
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
  addPriorScaleLine(figure, history, t0);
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
  const double t0 = runStart(histories);
  std::vector<ErrorLine> lines;
  for (const RunHistory* h : histories) {
    if (!h || !h->hasErrors()) continue;
    ErrorLine line{engineLabel(h->engine), engineColour(h->engine, lines.size()), {}, {}, false};
    for (const RunHistoryEntry& e : h->entries) {
      if (!std::isfinite(e.positionError)) continue;
      line.t.push_back(e.stats.t - t0);
      line.value.push_back(e.positionError);
    }
    lines.push_back(std::move(line));
  }
  drawErrorLines(figure, std::move(lines), t0);
}

RelationSeries relationSeries(const std::string& engine, const std::vector<TimedPose>& trajectory,
                              const std::vector<Relation>& relations, double timeOrigin) {
  RelationSeries series;
  series.engine = engine;
  series.summary = evaluateRelations(trajectory, relations);
  series.origin = timeOrigin;
  ErrorSeries e = relationsErrorSeries(trajectory, relations, timeOrigin);
  series.t = std::move(e.t);
  series.translation = std::move(e.value);
  return series;
}

void buildRelationsChart(ChartFigure& figure, const std::vector<RelationSeries>& series) {
  prepare(figure, "Error \xE2\x80\x94 relations (K\xC3\xBCmmerle 2009)", kTimeAxis,
          "translational error (m)");
  std::vector<ErrorLine> lines;
  for (const RelationSeries& s : series)
    lines.push_back(
        {engineLabel(s.engine), engineColour(s.engine, lines.size()), s.t, s.translation, true});
  drawErrorLines(figure, std::move(lines), series.empty() ? 0.0 : series.front().origin);
}

void buildErrorLinesChart(ChartFigure& figure, const std::string& title, const std::string& yTitle,
                          std::vector<ErrorLine> lines, double origin) {
  prepare(figure, title, kTimeAxis, yTitle);
  drawErrorLines(figure, std::move(lines), origin);
}

std::vector<bool> rightAxisGroups(const std::vector<ErrorLine>& lines) {
  std::vector<bool> right(lines.size(), false);
  if (lines.size() < 2) return right;
  std::vector<std::pair<double, std::size_t>> peaks;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    double peak = 1e-9;
    for (double v : lines[i].value)
      if (std::isfinite(v)) peak = std::max(peak, v);
    peaks.emplace_back(peak, i);
  }
  std::sort(peaks.begin(), peaks.end());
  std::size_t split = 1;  // first index of the larger group
  double best = 0.0;
  for (std::size_t k = 1; k < peaks.size(); ++k)
    if (const double ratio = peaks[k].first / peaks[k - 1].first; ratio > best) {
      best = ratio;
      split = k;
    }
  for (std::size_t k = split; k < peaks.size(); ++k) right[peaks[k].second] = true;
  return right;
}

}  // namespace pfslam
