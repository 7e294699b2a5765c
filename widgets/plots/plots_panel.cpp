#include "plots/plots_panel.h"

#include <QTabWidget>
#include <QVBoxLayout>

#include "bridge/vtk_view_widget.h"
#include "scene/charts.h"

namespace pfslam {

PlotsPanel::PlotsPanel(QWidget* parent) : QWidget(parent), tabs_(new QTabWidget(this)) {
  const QString names[] = {tr("N_eff"), tr("Weights"), tr("Time per step"), tr("Error")};
  const QString tips[] = {
      tr("Effective sample size 1/Σw² after each scan update; resampling steps marked"),
      tr("Histogram of the particle weights of the step shown"),
      tr("Wall-clock time per scan update, by phase (predict, update, map, resample)"),
      tr("Position and heading error of PF and DR against the ground truth (simulated "
         "runs)")};
  for (int i = 0; i < 4; ++i) {
    figures_.push_back(std::make_unique<ChartFigure>());
    auto* view = new VtkViewWidget(tabs_);
    view->setNavigation2d(false);
    view->setRenderer(figures_.back()->renderer());
    view->setMinimumHeight(160);
    views_.push_back(view);
    tabs_->addTab(view, names[i]);
    tabs_->setTabToolTip(i, tips[i]);
  }
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tabs_);
  refresh_.setSingleShot(true);
  refresh_.setInterval(kRefreshMs);
  connect(&refresh_, &QTimer::timeout, this, &PlotsPanel::refreshVisible);
  connect(tabs_, &QTabWidget::currentChanged, this, [this](int) { refreshVisible(); });
}

PlotsPanel::~PlotsPanel() {
  for (std::size_t i = 0; i < views_.size(); ++i)
    views_[i]->removeRenderer(figures_[i]->renderer());
}

void PlotsPanel::setHistories(const RunHistory* pf, const RunHistory* dr) {
  pf_ = pf;
  dr_ = dr;
  scheduleRefresh();
}

void PlotsPanel::historiesChanged() {
  scheduleRefresh();
}

void PlotsPanel::setSnapshot(SnapshotPtr snapshot) {
  snapshot_ = std::move(snapshot);
  if (currentKind() == PlotKind::Weights) scheduleRefresh();
}

PlotKind PlotsPanel::currentKind() const {
  return static_cast<PlotKind>(tabs_->currentIndex());
}

void PlotsPanel::scheduleRefresh() {
  if (!refresh_.isActive()) refresh_.start();
}

void PlotsPanel::refreshVisible() {
  if (!isVisible()) return;
  rebuild(currentKind());
}

void PlotsPanel::rebuild(PlotKind kind) {
  ChartFigure& figure = *figures_[static_cast<int>(kind)];
  const RunHistory empty;
  switch (kind) {
    case PlotKind::Neff:
      buildNeffChart(figure, pf_ ? *pf_ : empty);
      break;
    case PlotKind::Weights:
      if (snapshot_) buildWeightHistogram(figure, *snapshot_);
      break;
    case PlotKind::Timing:
      buildTimingChart(figure, pf_ ? *pf_ : empty);
      break;
    case PlotKind::Error: {
      std::vector<const RunHistory*> histories;
      if (pf_) histories.push_back(pf_);
      if (dr_) histories.push_back(dr_);
      buildErrorChart(figure, histories);
      break;
    }
  }
  views_[static_cast<int>(kind)]->update();
}

}  // namespace pfslam
