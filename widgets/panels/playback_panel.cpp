#include "panels/playback_panel.h"

#include <QAction>
#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolButton>

#include <algorithm>

#include "workbench/run_frame.h"

namespace pfslam {

namespace {

QToolButton* actionButton(QAction* action, QWidget* parent) {
  auto* button = new QToolButton(parent);
  button->setDefaultAction(action);
  button->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  return button;
}

QString formatDuration(double seconds) {
  const auto s = static_cast<long long>(seconds + 0.5);
  if (s >= 3600) return QString("%1 h %2 min").arg(s / 3600).arg((s % 3600) / 60);
  if (s >= 60) return QString("%1 min %2 s").arg(s / 60).arg(s % 60);
  return QString("%1 s").arg(s);
}

}  // namespace

PlaybackPanel::PlaybackPanel(const PlaybackActions& actions, QWidget* parent)
    : QWidget(parent),
      speed_(new QComboBox(this)),
      timeline_(new QSlider(Qt::Horizontal, this)),
      time_(new QLabel(this)),
      step_(new QLabel(this)),
      eta_(new QLabel(this)),
      progress_(new QProgressBar(this)) {
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(actionButton(actions.runPause, this));
  buttons->addWidget(actionButton(actions.step, this));
  buttons->addWidget(actionButton(actions.restart, this));
  buttons->addStretch();

  speed_->addItem(tr("As fast as possible"), 0.0);
  speed_->addItem(tr("×1 real time"), 1.0);
  speed_->addItem(tr("×10 real time"), 10.0);
  speed_->setToolTip(
      tr("Playback speed: as fast as the computer allows, or paced by the "
         "dataset clock (1 or 10 dataset seconds per wall-clock second)"));
  connect(speed_, &QComboBox::currentIndexChanged, this,
          [this](int) { emit speedChanged(speed()); });

  timeline_->setRange(0, 0);
  timeline_->setToolTip(
      tr("Timeline: drag to view a recorded step; at the right end the "
         "views follow the run"));
  connect(timeline_, &QSlider::valueChanged, this,
          [this](int value) { emit scrubbed(value, followsLive()); });

  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setToolTip(tr("Events processed in the selected time range"));
  time_->setToolTip(tr("Dataset time of the current step, from the start of the run"));
  step_->setToolTip(
      tr("Scan updates done of the scans in the selected time range, and events "
         "(odometry, IMU, scans, images) processed of the events in the run"));
  eta_->setToolTip(tr("Estimated wall-clock time to the end of the run"));

  auto* grid = new QGridLayout(this);
  grid->addLayout(buttons, 0, 0, 1, 2);
  grid->addWidget(new QLabel(tr("Speed"), this), 1, 0);
  grid->addWidget(speed_, 1, 1);
  grid->addWidget(new QLabel(tr("Timeline"), this), 2, 0);
  grid->addWidget(timeline_, 2, 1);
  grid->addWidget(time_, 3, 0, 1, 2);
  grid->addWidget(step_, 4, 0, 1, 2);
  grid->addWidget(progress_, 5, 0, 1, 2);
  grid->addWidget(eta_, 6, 0, 1, 2);
  grid->setRowStretch(7, 1);
  resetTimeline();
}

double PlaybackPanel::speed() const {
  return speed_->currentData().toDouble();
}

void PlaybackPanel::showProgress(const RunFrame& frame, double etaSeconds) {
  const double span = frame.tEnd - frame.tBegin;
  time_->setText(
      tr("Time %1 s / %2 s").arg(frame.t - frame.tBegin, 0, 'f', 2).arg(span, 0, 'f', 2));
  // Scans are what the filter updates on; events (odometry, IMU, images) are what the
  // run steps through: both counts, named.
  const std::size_t scan = frame.primary ? frame.primary->scansProcessed : 0;
  step_->setText(scans_ > 0 ? tr("Scan %1 of %2 \u00b7 event %3 of %4")
                                  .arg(scan)
                                  .arg(scans_)
                                  .arg(frame.done)
                                  .arg(frame.total)
                            : tr("Event %1 of %2 (no scans)").arg(frame.done).arg(frame.total));
  progress_->setValue(frame.total > 0 ? static_cast<int>(1000.0 * frame.done / frame.total) : 0);
  progress_->setFormat(frame.total > 0 ? QString("%p%") : tr("no events"));
  if (frame.total > 0 && frame.done >= frame.total)
    eta_->setText(tr("Run complete"));
  else
    eta_->setText(etaSeconds >= 0.0 ? tr("ETA %1").arg(formatDuration(etaSeconds)) : tr("ETA —"));
}

void PlaybackPanel::setRecordedCount(int count) {
  const bool live = followsLive();
  const QSignalBlocker block(timeline_);
  timeline_->setRange(0, std::max(0, count - 1));
  if (live) timeline_->setValue(timeline_->maximum());
}

void PlaybackPanel::showRecorded(int index) {
  const int value = std::clamp(index, 0, timeline_->maximum());
  if (timeline_->value() != value)
    timeline_->setValue(value);  // valueChanged → scrubbed
  else
    emit scrubbed(value, followsLive());
}

bool PlaybackPanel::followsLive() const {
  return timeline_->value() == timeline_->maximum();
}

void PlaybackPanel::resetTimeline() {
  const QSignalBlocker block(timeline_);
  timeline_->setRange(0, 0);
  timeline_->setValue(0);
  time_->setText(tr("Time —"));
  step_->setText(tr("Scan 0"));
  eta_->setText(tr("ETA —"));
  progress_->setValue(0);
}

}  // namespace pfslam
