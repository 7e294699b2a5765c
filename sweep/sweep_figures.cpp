#include "sweep/sweep_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

#include "sweep/plot_canvas.h"

namespace pfslam::sweep {
namespace {

constexpr int kWidth = 800, kHeight = 520;
constexpr double kLeft = 90, kRight = 30, kTop = 50, kBottom = 70;
const Rgb kAxis{40, 40, 40}, kGrid{225, 225, 225}, kSeed{120, 160, 210}, kMean{200, 60, 40};

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// A value axis over [lo, hi] with a little padding; maps data to pixels.
struct Scale {
  double lo = 0.0, hi = 1.0, p0 = 0.0, p1 = 1.0;
  double operator()(double v) const { return p0 + (v - lo) / (hi - lo) * (p1 - p0); }
  static Scale over(double lo, double hi, double p0, double p1) {
    if (!(hi > lo)) {
      const double pad = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
      lo -= pad;
      hi += pad;
    }
    const double pad = (hi - lo) * 0.08;
    return {lo - pad, hi + pad, p0, p1};
  }
};

void frame(PlotCanvas& c, const std::string& title, const std::string& xLabel,
           const std::string& yLabel) {
  c.text(kWidth / 2.0, 26, title, 16, 1);
  c.text(kWidth / 2.0, kHeight - 18, xLabel, 15, 1);
  c.text(kLeft + 6, kTop - 6, yLabel, 13, 0);
  c.line(kLeft, kHeight - kBottom, kWidth - kRight, kHeight - kBottom, kAxis, 1.5);
  c.line(kLeft, kTop, kLeft, kHeight - kBottom, kAxis, 1.5);
}

void yTicks(PlotCanvas& c, const Scale& y) {
  for (int i = 0; i <= 5; ++i) {
    const double v = y.lo + (y.hi - y.lo) * i / 5.0;
    c.line(kLeft, y(v), kWidth - kRight, y(v), kGrid);
    c.text(kLeft - 8, y(v) + 5, fmt(v), 13, 2);
  }
}

void xTicks(PlotCanvas& c, const Scale& x) {
  for (int i = 0; i <= 5; ++i) {
    const double v = x.lo + (x.hi - x.lo) * i / 5.0;
    c.line(x(v), kTop, x(v), kHeight - kBottom, kGrid);
    c.text(x(v), kHeight - kBottom + 20, fmt(v), 13, 1);
  }
}

using Draw = std::function<void(PlotCanvas&)>;

void writeBoth(const Draw& draw, const std::filesystem::path& base,
               std::vector<std::filesystem::path>& written) {
  for (const char* ext : {".png", ".svg"}) {
    auto canvas = std::string(ext) == ".png" ? makePngCanvas(kWidth, kHeight)
                                             : makeSvgCanvas(kWidth, kHeight);
    draw(*canvas);
    const auto file = std::filesystem::path(base.string() + ext);
    canvas->save(file);
    written.push_back(file);
  }
}

// Distinct values of `key` among the rows, in first-seen order (categorical x axis).
std::vector<nlohmann::json> levels(const std::vector<ResultRow>& rows, const std::string& key) {
  std::vector<nlohmann::json> out;
  for (const auto& r : rows) {
    if (!r.run.varied.contains(key)) continue;
    const auto& v = r.run.varied[key];
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void errorVsOption(PlotCanvas& c, const std::vector<ResultRow>& rows, const std::string& key,
                   std::size_t m, const std::string& metric) {
  const auto xs = levels(rows, key);
  std::vector<std::vector<double>> values(xs.size());
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& r : rows) {
    if (r.status != "ok" || std::isnan(r.metrics[m]) || !r.run.varied.contains(key)) continue;
    const auto i = std::find(xs.begin(), xs.end(), r.run.varied[key]) - xs.begin();
    values[i].push_back(r.metrics[m]);
    lo = std::min(lo, r.metrics[m]);
    hi = std::max(hi, r.metrics[m]);
  }
  frame(c, metric + " vs " + key + " (dots: seeds; bars: mean +/- std)", key, metric);
  const Scale y = Scale::over(lo, hi, kHeight - kBottom, kTop);
  yTicks(c, y);
  const double step = (kWidth - kLeft - kRight) / double(xs.size());
  double prevX = 0.0, prevY = 0.0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double x = kLeft + step * (i + 0.5);
    c.text(x, kHeight - kBottom + 20, valueText(xs[i]), 13, 1);
    if (values[i].empty()) continue;
    double sum = 0.0, sq = 0.0;
    for (std::size_t k = 0; k < values[i].size(); ++k) {
      const double v = values[i][k];
      sum += v;
      c.circle(x - 12 + 24.0 * (k + 0.5) / values[i].size(), y(v), 3.5, kSeed);
    }
    const double mean = sum / values[i].size();
    for (double v : values[i]) sq += (v - mean) * (v - mean);
    const double sd = std::sqrt(sq / values[i].size());
    c.line(x, y(mean - sd), x, y(mean + sd), kMean, 2);
    c.line(x - 6, y(mean - sd), x + 6, y(mean - sd), kMean, 2);
    c.line(x - 6, y(mean + sd), x + 6, y(mean + sd), kMean, 2);
    if (i > 0 && prevX > 0.0) c.line(prevX, prevY, x, y(mean), kMean, 2);
    c.circle(x, y(mean), 5, kMean);
    prevX = x;
    prevY = y(mean);
  }
}

// Viridis-like ramp (5 stops of matplotlib's viridis), t in [0, 1].
Rgb ramp(double t) {
  static const Rgb stops[] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4.0;
  const int i = std::min(3, int(t));
  const double f = t - i;
  const auto mix = [&](std::uint8_t a, std::uint8_t b) {
    return std::uint8_t(a + (b - a) * f + 0.5);
  };
  return {mix(stops[i].r, stops[i + 1].r), mix(stops[i].g, stops[i + 1].g),
          mix(stops[i].b, stops[i + 1].b)};
}

void heatMap(PlotCanvas& c, const std::vector<ResultRow>& rows, const std::string& kx,
             const std::string& ky, std::size_t m, const std::string& metric) {
  const auto xs = levels(rows, kx), ys = levels(rows, ky);
  std::map<std::pair<std::size_t, std::size_t>, std::pair<double, int>> cells;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& r : rows) {
    if (r.status != "ok" || std::isnan(r.metrics[m])) continue;
    if (!r.run.varied.contains(kx) || !r.run.varied.contains(ky)) continue;
    const std::size_t i = std::find(xs.begin(), xs.end(), r.run.varied[kx]) - xs.begin();
    const std::size_t j = std::find(ys.begin(), ys.end(), r.run.varied[ky]) - ys.begin();
    auto& cell = cells[{i, j}];
    cell.first += r.metrics[m];
    ++cell.second;
  }
  for (auto& [ij, cell] : cells) {
    cell.first /= cell.second;
    lo = std::min(lo, cell.first);
    hi = std::max(hi, cell.first);
  }
  frame(c, "mean " + metric + " over seeds: " + kx + " x " + ky, kx, ky);
  const double w = (kWidth - kLeft - kRight) / double(xs.size());
  const double h = (kHeight - kTop - kBottom) / double(ys.size());
  for (std::size_t i = 0; i < xs.size(); ++i)
    c.text(kLeft + w * (i + 0.5), kHeight - kBottom + 20, valueText(xs[i]), 13, 1);
  for (std::size_t j = 0; j < ys.size(); ++j)
    c.text(kLeft - 8, kHeight - kBottom - h * (j + 0.5) + 5, valueText(ys[j]), 13, 2);
  for (const auto& [ij, cell] : cells) {
    const double t = hi > lo ? (cell.first - lo) / (hi - lo) : 0.5;
    const double x = kLeft + w * ij.first, y = kHeight - kBottom - h * (ij.second + 1);
    c.rect(x + 1, y + 1, w - 2, h - 2, ramp(t));
    c.text(x + w / 2, y + h / 2 + 5, fmt(cell.first), 13, 1,
           t > 0.6 ? Rgb{0, 0, 0} : Rgb{255, 255, 255});
  }
}

void pareto(PlotCanvas& c, const std::vector<SummaryRow>& summary, std::size_t m,
            const std::string& metric) {
  const std::size_t w = metricIndex("wall_s");
  std::vector<std::pair<double, double>> pts;
  for (const auto& g : summary) {
    if (!std::isnan(g.mean[m]) && !std::isnan(g.mean[w])) pts.emplace_back(g.mean[w], g.mean[m]);
  }
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& [x, y] : pts) {
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  frame(c, "Pareto: mean " + metric + " vs mean wall time per setting", "wall time (s)", metric);
  const Scale sx = Scale::over(x0, x1, kLeft, kWidth - kRight);
  const Scale sy = Scale::over(y0, y1, kHeight - kBottom, kTop);
  xTicks(c, sx);
  yTicks(c, sy);
  std::sort(pts.begin(), pts.end());
  std::vector<std::pair<double, double>> front;  // non-dominated: lower wall and error
  for (const auto& p : pts) {
    if (front.empty() || p.second < front.back().second) front.push_back(p);
  }
  for (const auto& [x, y] : pts) c.circle(sx(x), sy(y), 4, kSeed);
  for (std::size_t i = 0; i < front.size(); ++i) {
    if (i > 0)
      c.line(sx(front[i - 1].first), sy(front[i - 1].second), sx(front[i].first),
             sy(front[i].second), kMean, 2);
    c.circle(sx(front[i].first), sy(front[i].second), 5, kMean);
  }
}

}  // namespace

std::string defaultMetric(const std::vector<ResultRow>& rows) {
  for (const auto& r : rows) {
    if (!std::isnan(r.metrics[metricIndex("relations_trans_m")])) return "relations_trans_m";
  }
  return "ate_rmse_m";
}

std::vector<std::filesystem::path> writeSweepFigures(const std::vector<ResultRow>& rows,
                                                     const std::vector<SummaryRow>& summary,
                                                     const std::vector<std::string>& keys,
                                                     const std::string& metric,
                                                     const std::filesystem::path& dir) {
  const std::size_t m = metricIndex(metric);
  std::vector<std::filesystem::path> written;
  const bool any = std::any_of(rows.begin(), rows.end(), [&](const ResultRow& r) {
    return r.status == "ok" && !std::isnan(r.metrics[m]);
  });
  if (!any) return written;
  std::filesystem::create_directories(dir);
  for (const auto& key : keys) {
    std::string safe = key;
    std::replace(safe.begin(), safe.end(), '.', '_');
    writeBoth([&](PlotCanvas& c) { errorVsOption(c, rows, key, m, metric); },
              dir / (metric + "_vs_" + safe), written);
  }
  if (keys.size() >= 2) {
    writeBoth([&](PlotCanvas& c) { heatMap(c, rows, keys[0], keys[1], m, metric); },
              dir / (metric + "_heatmap"), written);
  }
  writeBoth([&](PlotCanvas& c) { pareto(c, summary, m, metric); }, dir / (metric + "_pareto"),
            written);
  return written;
}

}  // namespace pfslam::sweep
