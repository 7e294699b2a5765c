#include "plots/plots_panel.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QHBoxLayout>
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
#include "scene/run_overlay.h"

namespace pfslam {

namespace {

// Runs A and B: every engine's recorded error series, in the colours of the map's A/B
// trajectories (scene/run_overlay.h), without the time cursor (they are other runs).
void buildRunComparisonChart(ChartFigure& figure, const RunRecordPtr& a, const RunRecordPtr& b) {
  std::vector<ErrorLine> lines;
  std::string kind;
  for (const auto& [run, tag] : {std::pair{a, "A"}, std::pair{b, "B"}}) {
    if (!run) continue;
    for (std::size_t i = 0; i < run->engines.size(); ++i) {
      const EngineRecord& e = run->engines[i];
      if (e.error.kind.empty()) continue;
      kind = e.error.kind;
      lines.push_back(
          {std::string(tag) + ": " + engineLabel(e.engine) + ", seed " + std::to_string(run->seed),
           runOverlayColour(tag[0] == 'B', i), e.error.t, e.error.value,
           e.error.kind == "relations"});
    }
  }
  const double cursor = figure.timeCursor();
  figure.setTimeCursor(std::numeric_limits<double>::quiet_NaN());
  buildErrorLinesChart(figure, "Error \xE2\x80\x94 runs A and B",
                       kind == "relations" ? "translational error (m)" : "position error (m)",
                       std::move(lines), 0.0);
  figure.setTimeCursor(cursor);
}

}  // namespace

PlotsPanel::PlotsPanel(QWidget* parent)
    : QWidget(parent),
      tabs_(new QTabWidget(this)),
      relationsLabel_(new QLabel(this)),
      errorAxes_(new QComboBox(this)) {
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
  errorAxes_->setObjectName("errorAxes");
  errorAxes_->addItems({tr("Linear"), tr("Logarithmic"), tr("Per series")});  // ErrorAxes order
  errorAxes_->setCurrentIndex(static_cast<int>(ErrorAxes::Log));
  errorAxes_->setToolTip(
      tr("Error plot y axis: logarithmic (metres of dead reckoning and centimetres of the "
         "filter both readable), linear, or per series (small and large errors each on "
         "their own linear axis, left and right)"));
  connect(errorAxes_, &QComboBox::currentIndexChanged, this, [this] { rebuild(PlotKind::Error); });
  // The axis choice shows under the Error tab only.
  auto* axesRow = new QWidget(this);
  auto* axesLayout = new QHBoxLayout(axesRow);
  axesLayout->setContentsMargins(0, 0, 0, 0);
  auto* axesLabel = new QLabel(tr("Error axis:"), axesRow);
  axesLabel->setBuddy(errorAxes_);
  axesLayout->addWidget(axesLabel);
  axesLayout->addWidget(errorAxes_, 1);
  layout->addWidget(axesRow);
  axesRow->setVisible(false);
  connect(tabs_, &QTabWidget::currentChanged, axesRow, [axesRow](int index) {
    axesRow->setVisible(index == static_cast<int>(PlotKind::Error));
  });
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

void PlotsPanel::setRunComparison(RunRecordPtr a, RunRecordPtr b) {
  runA_ = std::move(a);
  runB_ = std::move(b);
  rebuild(PlotKind::Error);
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
  figure.setErrorAxes(static_cast<ErrorAxes>(errorAxes_->currentIndex()));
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
      if (runA_ || runB_) {
        buildRunComparisonChart(figure, runA_, runB_);
        break;
      }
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
