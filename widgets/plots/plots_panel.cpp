#include "plots/plots_panel.h"

#include <QCheckBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLabel>
#include <QMouseEvent>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

#include "bridge/vtk_view_widget.h"
#include "scene/charts.h"
#include "scene/engine_labels.h"

namespace pfslam {

PlotsPanel::PlotsPanel(QWidget* parent)
    : QWidget(parent),
      tabs_(new QTabWidget(this)),
      relationsLabel_(new QLabel(this)),
      logScale_(new QCheckBox(tr("Log scale"), this)) {
  const QString names[] = {tr("N_eff"), tr("Weights"), tr("Time per step"), tr("Error")};
  const QString tips[] = {
      tr("Effective sample size 1/Σw² after each scan update; resampling steps marked"),
      tr("Histogram of the particle weights of the step shown"),
      tr("Wall-clock time per scan update, by phase (predict, update, map, resample)"),
      tr("Position error of both engines against the ground truth (simulated runs), or the "
         "relations error (Kümmerle 2009) when the dataset has a .relations file")};
  for (int i = 0; i < 4; ++i) {
    figures_.push_back(std::make_unique<ChartFigure>());
    auto* view = new VtkViewWidget(tabs_);
    view->setNavigation2d(false);
    view->setRenderer(figures_.back()->renderer());
    view->setMinimumHeight(160);
    view->installEventFilter(this);  // a click on a time chart seeks the run
    if (i != static_cast<int>(PlotKind::Weights))
      view->setToolTip(tr("Click to show the run at that time"));
    views_.push_back(view);
    tabs_->addTab(view, names[i]);
    tabs_->setTabToolTip(i, tips[i]);
  }
  // Every tab stays reachable in a narrow dock: the labels elide instead of the bar
  // growing scroll arrows.
  tabs_->setUsesScrollButtons(false);
  tabs_->setElideMode(Qt::ElideRight);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(tabs_);
  logScale_->setObjectName("logScale");
  logScale_->setChecked(true);
  logScale_->setToolTip(
      tr("Logarithmic error axis: errors of metres (dead reckoning) and of "
         "centimetres (the filter) both readable"));
  connect(logScale_, &QCheckBox::toggled, this, [this] { rebuild(PlotKind::Error); });
  layout->addWidget(logScale_);
  relationsLabel_->setObjectName("relationsLabel");
  relationsLabel_->setWordWrap(true);
  relationsLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  relationsLabel_->setToolTip(
      tr("Relations metric (Kümmerle et al. 2009): mean ± std of the translational and "
         "rotational error over the relations scored so far"));
  relationsLabel_->hide();
  layout->addWidget(relationsLabel_);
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

void PlotsPanel::setFrame(const RunFramePtr& frame) {
  frame_ = frame;
  // The time cursor: every time chart draws up to the step the map shows.
  const double cursor =
      frame && frame->done > 0 ? frame->t : std::numeric_limits<double>::quiet_NaN();
  for (const auto& figure : figures_) figure->setTimeCursor(cursor);
  setSnapshot(frame ? frame->primary : nullptr);
  scheduleRefresh();
}

bool PlotsPanel::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::MouseButtonPress) return QWidget::eventFilter(watched, event);
  const auto* press = static_cast<QMouseEvent*>(event);
  const auto it = std::find(views_.begin(), views_.end(), watched);
  if (it == views_.end() || press->button() != Qt::LeftButton) return false;
  const ChartFigure& figure = *figures_[static_cast<std::size_t>(it - views_.begin())];
  const double t = figure.timeAt(press->position().x() * (*it)->devicePixelRatioF());
  if (!std::isfinite(t)) return false;
  emit seekRequested(t);
  return true;
}

void PlotsPanel::setRelations(std::shared_ptr<const std::vector<Relation>> relations,
                              const QString& file) {
  relations_ = std::move(relations);
  relationsFile_ = file;
  relationsLabel_->setVisible(relations_ != nullptr);
  refreshRelations();
  scheduleRefresh();
}

PlotKind PlotsPanel::currentKind() const {
  return static_cast<PlotKind>(tabs_->currentIndex());
}

void PlotsPanel::scheduleRefresh() {
  if (!refresh_.isActive()) refresh_.start();
}

void PlotsPanel::refreshVisible() {
  if (!isVisible()) return;
  refreshRelations();
  rebuild(currentKind());
}

void PlotsPanel::refreshRelations() {
  if (!relations_) return;
  QStringList parts;
  std::size_t scored = 0;
  for (const SnapshotPtr& s :
       {frame_ ? frame_->primary : nullptr, frame_ ? frame_->compared : nullptr}) {
    if (!s) continue;
    const RelationsError e = evaluateRelations(s->trajectory, *relations_);
    scored = std::max(scored, e.scored);
    if (e.scored == 0) continue;
    parts << tr("%1 %2 ± %3 m, %4 ± %5°")
                 .arg(QString::fromStdString(engineLabel(s->engine)))
                 .arg(e.translation.mean, 0, 'f', 3)
                 .arg(e.translation.std, 0, 'f', 3)
                 .arg(e.rotation.mean, 0, 'f', 2)
                 .arg(e.rotation.std, 0, 'f', 2);
  }
  relationsLabel_->setText(tr("Relations error (%1, %2 of %3 scored): %4")
                               .arg(QFileInfo(relationsFile_).fileName())
                               .arg(scored)
                               .arg(relations_->size())
                               .arg(parts.isEmpty() ? tr("none reached yet") : parts.join("; ")));
}

void PlotsPanel::rebuild(PlotKind kind) {
  QElapsedTimer clock;
  clock.start();
  ChartFigure& figure = *figures_[static_cast<int>(kind)];
  VtkViewWidget* view = views_[static_cast<int>(kind)];
  figure.setPlotColumns(static_cast<int>(view->width() * view->devicePixelRatioF()));
  figure.setLogScaleY(logScale_->isChecked());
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
      if (relations_) {
        std::vector<RelationSeries> series;
        for (const SnapshotPtr& s :
             {frame_ ? frame_->primary : nullptr, frame_ ? frame_->compared : nullptr})
          if (s)
            series.push_back(relationSeries(s->engine, s->trajectory, *relations_, frame_->tBegin));
        buildRelationsChart(figure, series);
        break;
      }
      std::vector<const RunHistory*> histories;
      if (pf_) histories.push_back(pf_);
      if (dr_) histories.push_back(dr_);
      buildErrorChart(figure, histories);
      break;
    }
  }
  views_[static_cast<int>(kind)]->update();
  rebuildMs_ += clock.nsecsElapsed() / 1e6;
}

}  // namespace pfslam
