#pragma once
// Run figures as VTK charts (vtkChartXY in a vtkContextScene), so that the same code
// draws in the GUI (through VtkViewWidget) and headless (renderToImage, writePng):
//  - N_eff over time with resampling steps marked,
//  - the histogram of particle weights of one snapshot,
//  - wall time per step and phase (ms),
//  - position / heading error against the ground truth.
#include <memory>
#include <string>
#include <vector>

#include "eval/relations.h"
#include "runs/run_record.h"
#include "scene/scene_options.h"
#include "slam/run_history.h"
#include "slam/snapshot.h"

class vtkRenderer;
class vtkChartXY;

namespace pfslam {

// The y axes of error charts: one shared linear or logarithmic axis (values floored at
// ChartFigure::kLogFloor; drawn as log10 on an axis labelled 0.001, 0.01, …), or one linear axis
// per group of series of like magnitude — the series sorted by their largest value are split at the
// largest ratio between neighbours, the smaller ones on the left axis, the larger on the right (a
// filter's centimetres and dead reckoning's metres each fill their own axis).
enum class ErrorAxes { Linear = 0, Log = 1, PerSeries = 2 };

class ChartFigure {
 public:
  ChartFigure();
  ~ChartFigure();
  ChartFigure(const ChartFigure&) = delete;
  ChartFigure& operator=(const ChartFigure&) = delete;

  // The renderer that draws the chart (a vtkContextActor in it); add it to a window.
  vtkRenderer* renderer() const;
  vtkChartXY* chart() const;
  // Font size of titles, axis labels and legend, pixels (applied by the build* calls).
  void setFontSize(int pixels);
  int fontSize() const;
  // Error charts: logarithmic y axis (errors of metres and of centimetres both readable;
  // values are floored at kLogFloor). Applied by the next build* call.
  void setLogScaleY(bool on);
  bool logScaleY() const;
  void setErrorAxes(ErrorAxes axes);
  ErrorAxes errorAxes() const;
  // Long series are reduced to the min and max of each of this many time columns (the
  // chart's width in pixels; 0 = every sample drawn). Applied by the next build* call.
  void setPlotColumns(int columns);
  int plotColumns() const;
  // The shared time cursor: a vertical line at this time (the dataset's clock, seconds,
  // as in StepStats::t; NaN = none) on the time charts, their data drawn up to it.
  void setTimeCursor(double t);
  double timeCursor() const;

  // The time the chart's time axis counts from (dataset clock, s), set by the build*
  // calls; timeAt() maps a point in renderer pixels (x from the left) to the dataset
  // time under it, NaN when the chart has no time axis drawn yet.
  double timeOrigin() const;
  void setTimeOrigin(double t0);
  double timeAt(double x) const;

  static constexpr double kLogFloor = 1e-3;  // metres, the log axis' lowest value

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Reduces (t, y) in place to at most 2 × `columns` samples: for each of `columns`
// equal time spans, the minimum and the maximum in their time order (M4-style
// decimation: the drawn envelope is the same as with every sample). columns ≤ 0 or a
// short series: unchanged.
void decimateMinMax(std::vector<double>& t, std::vector<double>& y, int columns);

// Each function clears `figure`'s chart and fills it from the data. Rebuilding is
// cheap (tables of a few thousand rows); call again when the history grows.
// Time axes count seconds since the run's first event (its first history entry), as
// the Playback panel does: datasets stamp in their own clock (CARMEN: Unix time).
// N_eff with the resampling steps as a rug; when the history reports rbpf's adaptive
// odometry-prior scale (StepStats::priorScale), that too, on the right axis.
void buildNeffChart(ChartFigure& figure, const RunHistory& history);
void buildWeightHistogram(ChartFigure& figure, const Snapshot& snapshot, int bins = 30);
void buildTimingChart(ChartFigure& figure, const RunHistory& history);
// Plots every history that has errors (e.g. PF and DR), one colour each.
void buildErrorChart(ChartFigure& figure, const std::vector<const RunHistory*>& histories);

// One engine's relations error (Kümmerle 2009, eval/relations.h) per relation scored so
// far: t = the relation's second time stamp minus `timeOrigin` (the run's first event,
// seconds), translational error in metres.
struct RelationSeries {
  std::string engine;
  std::vector<double> t;
  std::vector<double> translation;  // m
  RelationsError summary;           // over the relations scored
  double origin = 0.0;              // s: the timeOrigin the times count from
};
RelationSeries relationSeries(const std::string& engine, const std::vector<TimedPose>& trajectory,
                              const std::vector<Relation>& relations, double timeOrigin);
// Translational relations error per relation, one colour per engine.
void buildRelationsChart(ChartFigure& figure, const std::vector<RelationSeries>& series);

// One line of an error chart: times in seconds since the run's first event (`origin`
// of the chart, dataset clock), errors in metres; `points` draws markers (one per
// relation) instead of a line.
struct ErrorLine {
  std::string label;
  Rgb colour{0.0, 0.0, 0.0};
  std::vector<double> t;
  std::vector<double> value;
  bool points = false;
};
// The error series of recorded runs (the Runs panel's A and B), one line each, on the
// figure's error axes; `origin` as above.
void buildErrorLinesChart(ChartFigure& figure, const std::string& title, const std::string& yTitle,
                          std::vector<ErrorLine> lines, double origin);
// Which lines go on the right axis in ErrorAxes::PerSeries (true = right); exposed for tests.
std::vector<bool> rightAxisGroups(const std::vector<ErrorLine>& lines);

}  // namespace pfslam
