#include "scene/map_figure.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "scene/camera_2d.h"
#include "scene/detail/colour_maps.h"
#include "scene/detail/legend_layer.h"

namespace pfslam {

int figureFontPixels(double points, double dpi) {
  return std::max(8, static_cast<int>(std::lround(points * dpi / 72.0)));
}

std::vector<double> niceTicks(double lo, double hi, int count) {
  std::vector<double> ticks;
  if (!(hi > lo) || count < 1) return ticks;
  const double raw = (hi - lo) / count;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double mantissa = 10.0;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw) {
      mantissa = m;
      break;
    }
  const double step = mantissa * decade;
  // k · mantissa / 10^-e for decades below 1: 3 / 10 is the double nearest 0.3, 3 × 0.1 is not.
  const double inverse = decade < 1.0 ? std::round(1.0 / decade) : 0.0;
  for (auto k = static_cast<long long>(std::ceil(lo / step - 1e-9));; ++k) {
    const double v = inverse > 0.0 ? k * mantissa / inverse : k * step;
    if (v > hi + 1e-9 * step) break;
    ticks.push_back(v);
  }
  return ticks;
}

namespace {

// Characters' width as a fraction of the text height (VTK's Arial, digits and lower case).
constexpr double kCharWidth = 0.6;

std::string tickLabel(double v, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

double tickStep(const std::vector<double>& ticks) {
  return ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
}

}  // namespace

struct MapFigure::Impl {
  vtkNew<vtkRenderer> frame;
  std::vector<MapFigurePanel> panels;
  MapFigureStyle style;
  int width = 0, height = 0, font = 16;
  std::vector<PixelRect> rects, labels;
  PixelRect legend, bar;
  Bounds2 box;
  std::vector<double> xTicks, yTicks;
  vtkNew<vtkPoints> linePoints;
  vtkNew<vtkCellArray> lineCells;
  vtkNew<vtkPolyData> lines;
  vtkNew<vtkActor2D> linesActor;
  std::vector<vtkSmartPointer<vtkTextActor>> texts;
  vtkNew<vtkLegendBoxActor> legendActor;
  vtkNew<vtkScalarBarActor> barActor;
  vtkSmartPointer<vtkLookupTable> lut = detail::makeViridisLut();

  void line(double x0, double y0, double x1, double y1) {
    const vtkIdType a = linePoints->InsertNextPoint(x0, y0, 0.0);
    const vtkIdType b = linePoints->InsertNextPoint(x1, y1, 0.0);
    const vtkIdType ids[2] = {a, b};
    lineCells->InsertNextCell(2, ids);
  }
  // Text at (x, y) pixels; h/v: 0 = left/bottom, 1 = centre, 2 = right/top.
  PixelRect text(const std::string& s, double x, double y, double size, int h, int v,
                 bool bold = false, double orientation = 0.0);
  void prepareScenes();
  void layOut();
  void drawAxes(std::size_t i, bool yLabels);
  void placeLegendAndBar(double x, double top);
};

PixelRect MapFigure::Impl::text(const std::string& s, double x, double y, double size, int h, int v,
                                bool bold, double orientation) {
  auto actor = vtkSmartPointer<vtkTextActor>::New();
  actor->SetInput(s.c_str());
  actor->SetTextScaleModeToNone();
  vtkTextProperty* p = actor->GetTextProperty();
  p->SetFontSize(static_cast<int>(std::lround(size)));
  p->SetColor(0.1, 0.1, 0.1);
  p->SetBold(bold);
  p->ShadowOff();
  p->SetOrientation(orientation);
  if (h == 0) p->SetJustificationToLeft();
  if (h == 1) p->SetJustificationToCentered();
  if (h == 2) p->SetJustificationToRight();
  if (v == 0) p->SetVerticalJustificationToBottom();
  if (v == 1) p->SetVerticalJustificationToCentered();
  if (v == 2) p->SetVerticalJustificationToTop();
  actor->SetDisplayPosition(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)));
  frame->AddViewProp(actor);
  texts.push_back(actor);
  // The box it covers (estimated from the character count; rotated text: swapped).
  double w = kCharWidth * size * static_cast<double>(s.size()), ht = size;
  if (orientation != 0.0) std::swap(w, ht);
  const double left = h == 0 ? x : h == 1 ? x - 0.5 * w : x - w;
  const double bottom = v == 0 ? y : v == 1 ? y - 0.5 * ht : y - ht;
  return {left, bottom, left + w, bottom + ht};
}

void MapFigure::Impl::prepareScenes() {
  for (const MapFigurePanel& p : panels) {
    SceneOptions o = p.scene->options();
    o.showLegend = false;  // drawn beside the panels instead
    o.showScaleBar = false;
    o.showWeightBar = false;
    o.fontSize = font;
    p.scene->setOptions(o);
    p.scene->setTitle("");
    p.scene->cancelPendingFit();
  }
  box = style.view;
  if (box.empty())
    for (const MapFigurePanel& p : panels) box.include(p.scene->dataBounds());
  if (box.empty()) box = Bounds2{-5.0, 5.0, -5.0, 5.0};
  const double margin = 0.03 * std::max(box.xmax - box.xmin, box.ymax - box.ymin);
  box = {box.xmin - margin, box.xmax + margin, box.ymin - margin, box.ymax + margin};
}

void MapFigure::Impl::layOut() {
  const double f = font;
  std::vector<LegendEntry> entries;
  for (const MapFigurePanel& p : panels)
    for (const LegendEntry& e : p.scene->legendEntries())
      if (std::none_of(entries.begin(), entries.end(),
                       [&](const LegendEntry& k) { return k.label == e.label; }))
        entries.push_back(e);
  std::size_t longest = 0;
  for (const LegendEntry& e : entries) longest = std::max(longest, e.label.size());
  double lo = 0.0, hi = 0.0;
  const bool cloud = !panels.empty() && panels.back().scene->particleColourRange(lo, hi);
  const double legendW = entries.empty() ? 0.0 : (kCharWidth * longest + 3.5) * f;
  const double column = std::max(legendW, cloud ? 7.0 * f : 0.0);
  const bool captions = std::any_of(panels.begin(), panels.end(),
                                    [](const MapFigurePanel& p) { return !p.caption.empty(); });
  const double top = 0.8 * f + (style.title.empty() ? 0.0 : 2.0 * f) + (captions ? 1.8 * f : 0.0);
  const double bottom = 0.4 * f + 1.4 * f + 1.6 * f + 0.6 * f;
  // y tick labels: as wide as the longest label for a provisional tick set.
  const double plotH = height - top - bottom;
  yTicks = niceTicks(box.ymin, box.ymax, std::clamp(static_cast<int>(plotH / (3.5 * f)), 2, 10));
  std::size_t yChars = 1;
  for (double v : yTicks) yChars = std::max(yChars, tickLabel(v, tickStep(yTicks)).size());
  const double left = 0.6 * f + 1.6 * f + kCharWidth * f * yChars + 0.9 * f;
  const double right = column > 0.0 ? column + 2.0 * f : 0.8 * f;
  const double gap = 1.5 * f;
  const auto n = static_cast<double>(panels.size());
  const double slotW = (width - left - right - gap * (n - 1.0)) / n;
  const double bw = box.xmax - box.xmin, bh = box.ymax - box.ymin;
  const double metresPerPixel = std::max(bw / slotW, bh / plotH);
  const double w = bw / metresPerPixel, h = bh / metresPerPixel;
  // The panels side by side, as a group centred in the space left of the column.
  const double groupW = n * w + (n - 1.0) * gap;
  const double x0 = left + 0.5 * (width - left - right - groupW);
  // Vertically, the title, captions, panels and x axis as a group centred in the figure.
  const double y0 = bottom + 0.5 * (plotH - h);
  const double titleY = y0 + h + (captions ? 1.8 * f : 0.0) + 0.6 * f;
  rects.clear();
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const double px = x0 + static_cast<double>(i) * (w + gap);
    rects.push_back({px, y0, px + w, y0 + h});
    vtkRenderer* r = panels[i].scene->renderer();
    r->SetViewport(px / width, y0 / height, (px + w) / width, (y0 + h) / height);
    fitCamera2d(r, box, static_cast<int>(std::lround(w)), static_cast<int>(std::lround(h)), 0.0);
    drawAxes(i, i == 0);
    if (!panels[i].caption.empty())
      text(panels[i].caption, px + 0.5 * w, y0 + h + 0.5 * f, 1.1 * f, 1, 0, true);
  }
  if (!style.title.empty()) text(style.title, x0 + 0.5 * groupW, titleY, 1.25 * f, 1, 0, true);
  // The legend and the bar: right of the last panel, from its top down.
  const double columnX = x0 + groupW + 2.0 * f;
  if (!entries.empty()) {
    detail::LegendLayer::fill(legendActor, entries, {0.1, 0.1, 0.1});
    const double lh = (1.7 * static_cast<double>(entries.size()) + 0.6) * f;
    legend = {columnX, y0 + h - lh, columnX + legendW, y0 + h};
    legendActor->SetPosition(legend.x0 / width, legend.y0 / height);
    legendActor->SetPosition2(legend.width() / width, legend.height() / height);
    legendActor->GetEntryTextProperty()->SetFontSize(font);
    legendActor->VisibilityOn();
  }
  if (cloud) {
    lut->SetRange(lo, hi);
    const double barTop = (entries.empty() ? y0 + h : legend.y0) - 1.5 * f;
    const double barH = std::max(9.0 * f, 0.4 * h);
    bar = {columnX, std::max(y0, barTop - barH), columnX + 7.0 * f, barTop};
    barActor->SetPosition(bar.x0 / width, bar.y0 / height);
    barActor->SetPosition2(bar.width() / width, bar.height() / height);
    barActor->SetBarRatio(1.2 * f / bar.width());
    barActor->VisibilityOn();
  }
}

void MapFigure::Impl::drawAxes(std::size_t i, bool yLabels) {
  const PixelRect& r = rects[i];
  const double f = font, tick = 0.4 * f;
  const double metresPerPixel = (box.xmax - box.xmin) / r.width();
  // The frame just outside the map's viewport (the map renderer covers the inside).
  const double o = 1.0;
  line(r.x0 - o, r.y0 - o, r.x1 + o, r.y0 - o);
  line(r.x1 + o, r.y0 - o, r.x1 + o, r.y1 + o);
  line(r.x1 + o, r.y1 + o, r.x0 - o, r.y1 + o);
  line(r.x0 - o, r.y1 + o, r.x0 - o, r.y0 - o);
  // x: about one tick per 6 label widths.
  xTicks =
      niceTicks(box.xmin, box.xmax, std::clamp(static_cast<int>(r.width() / (4.0 * f)), 2, 12));
  for (double v : xTicks) {
    const double px = r.x0 + (v - box.xmin) / metresPerPixel;
    line(px, r.y0 - o, px, r.y0 - o - tick);
    labels.push_back(text(tickLabel(v, tickStep(xTicks)), px, r.y0 - tick - 0.3 * f, f, 1, 2));
  }
  text("x (m)", 0.5 * (r.x0 + r.x1), r.y0 - tick - 1.6 * f, f, 1, 2);
  for (double v : yTicks) {
    const double py = r.y0 + (v - box.ymin) / metresPerPixel;
    line(r.x0 - o, py, r.x0 - o - tick, py);
    if (yLabels)
      labels.push_back(text(tickLabel(v, tickStep(yTicks)), r.x0 - tick - 0.4 * f, py, f, 2, 1));
  }
  if (yLabels) {
    std::size_t chars = 1;
    for (double v : yTicks) chars = std::max(chars, tickLabel(v, tickStep(yTicks)).size());
    text("y (m)", r.x0 - tick - 0.9 * f - kCharWidth * f * chars, 0.5 * (r.y0 + r.y1), f, 1, 0,
         false, 90.0);
  }
}

MapFigure::MapFigure(std::vector<MapFigurePanel> panels, const MapFigureStyle& style, int width,
                     int height)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.panels = std::move(panels);
  d.style = style;
  d.width = width;
  d.height = height;
  d.font = figureFontPixels(style.fontPoints, style.dpi);
  d.frame->SetBackground(1.0, 1.0, 1.0);
  d.lines->SetPoints(d.linePoints);
  d.lines->SetLines(d.lineCells);
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(d.lines);
  d.linesActor->SetMapper(mapper);
  d.linesActor->GetProperty()->SetColor(0.1, 0.1, 0.1);
  d.linesActor->GetProperty()->SetLineWidth(std::max(1.0f, static_cast<float>(d.font) / 14.0f));
  d.frame->AddViewProp(d.linesActor);
  // The legend: a plain box beside the map (no background over anything).
  d.legendActor->BorderOn();
  d.legendActor->LockBorderOn();
  d.legendActor->ScalarVisibilityOn();
  d.legendActor->GetProperty()->SetColor(0.3, 0.3, 0.3);
  d.legendActor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  d.legendActor->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  d.legendActor->SetPadding(std::max(2, d.font / 4));
  d.legendActor->VisibilityOff();
  d.frame->AddViewProp(d.legendActor);
  // The weight colour bar: vertical, its labels right of it (never side by side).
  d.barActor->SetLookupTable(d.lut);
  d.barActor->SetTitle("weight \xC3\x97 N");
  d.barActor->SetOrientationToVertical();
  d.barActor->SetTextPositionToSucceedScalarBar();
  d.barActor->SetNumberOfLabels(5);
  d.barActor->SetLabelFormat("%.2g");
  d.barActor->UnconstrainedFontSizeOn();
  d.barActor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  for (vtkTextProperty* t :
       {d.barActor->GetTitleTextProperty(), d.barActor->GetLabelTextProperty()}) {
    t->SetFontSize(d.font);
    t->SetColor(0.1, 0.1, 0.1);
    t->BoldOff();
    t->ItalicOff();
    t->ShadowOff();
  }
  d.barActor->VisibilityOff();
  d.frame->AddViewProp(d.barActor);
  if (d.panels.empty()) return;
  d.prepareScenes();
  d.layOut();
  d.lines->Modified();
}

MapFigure::~MapFigure() = default;

std::vector<vtkRenderer*> MapFigure::renderers() const {
  std::vector<vtkRenderer*> r{impl_->frame};
  for (const MapFigurePanel& p : impl_->panels) r.push_back(p.scene->renderer());
  return r;
}
const std::vector<PixelRect>& MapFigure::panelRects() const {
  return impl_->rects;
}
PixelRect MapFigure::legendRect() const {
  return impl_->legend;
}
PixelRect MapFigure::colourBarRect() const {
  return impl_->bar;
}
const std::vector<PixelRect>& MapFigure::labelRects() const {
  return impl_->labels;
}
Bounds2 MapFigure::worldBox() const {
  return impl_->box;
}
const std::vector<double>& MapFigure::xTicks() const {
  return impl_->xTicks;
}
int MapFigure::fontPixels() const {
  return impl_->font;
}

}  // namespace pfslam
