#include "panels/dataset_panel.h"

#include <cmath>
#include <limits>

#include <QDoubleSpinBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include "panels/form_fields.h"

namespace pfslam {

namespace {
// Time fields span up to a day of recording; an end of 0 means "to the end".
constexpr double kMaxSeconds = 86400.0;
}  // namespace

DatasetPanel::DatasetPanel(QWidget* parent)
    : QWidget(parent), recent_(new QListWidget(this)), summary_(new QPlainTextEdit(this)) {
  auto* openFolder = new QPushButton(tr("Open folder…"), this);
  auto* openFile = new QPushButton(tr("Open file…"), this);
  auto* demo = new QPushButton(tr("Demo world"), this);
  openFolder->setToolTip(tr("Open a dataset folder (ECE276A, THOR, KAIST)"));
  openFile->setToolTip(tr("Open a dataset file (CARMEN .clf/.log, optionally .gz/.bz2)"));
  demo->setToolTip(tr("The built-in simulated world with ground truth"));
  connect(openFolder, &QPushButton::clicked, this, &DatasetPanel::openFolderRequested);
  connect(openFile, &QPushButton::clicked, this, &DatasetPanel::openFileRequested);
  connect(demo, &QPushButton::clicked, this, &DatasetPanel::demoRequested);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(openFolder);
  buttons->addWidget(openFile);
  buttons->addWidget(demo);

  recent_->setToolTip(tr("Recently opened datasets: double-click to open"));
  recent_->setMaximumHeight(110);
  connect(recent_, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
    emit recentRequested(item->data(Qt::UserRole).toString());
  });

  summary_->setReadOnly(true);
  summary_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  // Long paths and stream lines wrap at the panel's width instead of being cut off.
  summary_->setLineWrapMode(QPlainTextEdit::WidgetWidth);
  summary_->setWordWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
  summary_->setToolTip(tr("Streams of the loaded dataset (as printed by `pfslam info`)"));
  summary_->setPlaceholderText(tr("No dataset loaded"));

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buttons);
  layout->addWidget(new QLabel(tr("Recent"), this));
  layout->addWidget(recent_);
  layout->addWidget(new QLabel(tr("Summary"), this));
  layout->addWidget(summary_, 1);
  layout->addWidget(buildSensorForm());
}

QWidget* DatasetPanel::buildSensorForm() {
  auto* box = new QGroupBox(tr("Time range and sensor"), this);
  auto* form = new QFormLayout(box);
  timeBegin_ = makeDoubleField({0.0, kMaxSeconds, 1.0, 2, tr(" s"),
                                tr("Start of the run, seconds after the dataset's first time "
                                   "stamp")},
                               0.0, box);
  timeEnd_ = makeDoubleField({0.0, kMaxSeconds, 1.0, 2, tr(" s"),
                              tr("End of the run, seconds after the dataset's first time stamp "
                                 "(0 = to the end)")},
                             0.0, box);
  timeEnd_->setSpecialValueText(tr("end"));
  maxRange_ = makeDoubleField({0.5, 200.0, 1.0, 1, tr(" m"),
                               tr("LiDAR maximum range: returns at or beyond it count as "
                                  "\"no return\" and are not mapped")},
                              ScanOptions{}.maxRange, box);
  decimation_ = makeIntField({1, 32, 1, tr(" beams"),
                              tr("Use every k-th beam of each scan (1 = all beams); fewer "
                                 "beams run faster")},
                             1, box);
  decimation_->setPrefix(tr("every "));
  decimation_->setSpecialValueText(tr("every beam"));  // not "every 1 beams"
  for (QDoubleSpinBox* field : {timeBegin_, timeEnd_, maxRange_})
    connect(field, &QDoubleSpinBox::valueChanged, this, &DatasetPanel::settingsEdited);
  connect(decimation_, &QSpinBox::valueChanged, this, &DatasetPanel::settingsEdited);
  form->addRow(tr("From"), timeBegin_);
  form->addRow(tr("To"), timeEnd_);
  form->addRow(tr("Max range"), maxRange_);
  form->addRow(tr("Beams"), decimation_);
  return box;
}

void DatasetPanel::applyTo(RunSettings& settings) const {
  settings.timeBegin = timeBegin_->value();
  settings.timeEnd =
      timeEnd_->value() <= 0.0 ? std::numeric_limits<double>::infinity() : timeEnd_->value();
  settings.slam.scan.maxRange = maxRange_->value();
  settings.slam.scan.beamStride = decimation_->value();
}

void DatasetPanel::showSettings(const RunSettings& settings) {
  setSilently(timeBegin_, settings.timeBegin);
  setSilently(timeEnd_, std::isinf(settings.timeEnd) ? 0.0 : settings.timeEnd);
  setSilently(maxRange_, settings.slam.scan.maxRange);
  setSilently(decimation_, settings.slam.scan.beamStride);
}

void DatasetPanel::setRecent(const QStringList& paths) {
  recent_->clear();
  for (const QString& path : paths) {
    auto* item = new QListWidgetItem(path == "demo" ? tr("Demo world") : path, recent_);
    item->setData(Qt::UserRole, path);
    item->setToolTip(path);
  }
}

void DatasetPanel::setSummary(const QString& source, const QString& summary) {
  summary_->setPlainText(source.isEmpty() ? summary : source + "\n\n" + summary);
}

}  // namespace pfslam
