#include "panels/runs_panel.h"

#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPixmap>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <functional>

#include "runs/run_store.h"
#include "scene/engine_labels.h"

namespace pfslam {

namespace {

constexpr int kThumbWidth = 64, kThumbHeight = 48;

QString number(double v, int decimals) {
  return std::isfinite(v) ? QString::number(v, 'f', decimals) : QString::fromUtf8("\u2014");
}

// One row of the scores table: a label and a value of (run, engine index).
struct ScoreRow {
  QString label;
  std::function<double(const RunRecord&, std::size_t)> value;
  int decimals;
};

std::vector<ScoreRow> scoreRows() {
  auto score = [](const char* path) {
    return [path](const RunRecord& r, std::size_t i) { return r.score(i, path); };
  };
  return {
      {QObject::tr("relations error, mean (m)"), score("relations/translationM/mean"), 4},
      {QObject::tr("relations error, std (m)"), score("relations/translationM/std"), 4},
      {QObject::tr("relations rotation, mean (\u00b0)"), score("relations/rotationDeg/mean"), 3},
      {QObject::tr("ATE RMSE (m)"), score("groundTruth/ate/rmse"), 4},
      {QObject::tr("map accuracy"), score("groundTruth/map/accuracy"), 4},
      {QObject::tr("wall time (s)"),
       [](const RunRecord& r, std::size_t i) {
         return i < r.engines.size() ? r.engines[i].wallSeconds : std::nan("");
       },
       2}};
}

QString engineOf(const RunRecordPtr& run, std::size_t i) {
  return run && i < run->engines.size() ? QString::fromStdString(run->engines[i].engine)
                                        : QString();
}

}  // namespace

double mainError(const RunRecord& run) {
  const double relations = run.score(0, "relations/translationM/mean");
  return std::isfinite(relations) ? relations : run.score(0, "groundTruth/ate/rmse");
}

RunsPanel::RunsPanel(QWidget* parent)
    : QWidget(parent),
      projectLabel_(new QLabel(this)),
      table_(new QTableWidget(0, 5, this)),
      a_(new QComboBox(this)),
      b_(new QComboBox(this)),
      scores_(new QTableWidget(0, 3, this)),
      apply_(new QPushButton(tr("Apply parameters"), this)),
      delete_(new QPushButton(tr("Delete"), this)) {
  projectLabel_->setObjectName("projectLabel");
  projectLabel_->setWordWrap(true);
  projectLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* open = new QPushButton(tr("Open project\u2026"), this);
  open->setToolTip(
      tr("Choose the project folder whose runs are listed (and where new runs "
         "are saved)"));
  connect(open, &QPushButton::clicked, this, &RunsPanel::openProjectRequested);
  table_->setObjectName("runsTable");
  table_->setHorizontalHeaderLabels(
      {tr("Map"), tr("Run"), tr("Error (m)"), tr("Dataset"), tr("Finished (UTC)")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setIconSize(QSize(kThumbWidth, kThumbHeight));
  table_->verticalHeader()->setDefaultSectionSize(kThumbHeight + 4);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setToolTip(
      tr("Runs that reached their end; Error: the main engine's relations error "
         "or its ATE against the ground truth"));
  a_->setObjectName("runA");
  b_->setObjectName("runB");
  a_->setToolTip(tr("Run A: overlaid on the map and in the Error plot"));
  b_->setToolTip(tr("Run B: overlaid on the map and in the Error plot"));
  connect(a_, &QComboBox::currentIndexChanged, this, &RunsPanel::onChoice);
  connect(b_, &QComboBox::currentIndexChanged, this, &RunsPanel::onChoice);
  scores_->setObjectName("scoresTable");
  scores_->setHorizontalHeaderLabels({tr("A"), tr("B"), tr("B \u2212 A")});
  scores_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  scores_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  apply_->setToolTip(
      tr("Load the selected run's parameters (and seed) into the Parameters "
         "panel; the run restarts with them"));
  connect(apply_, &QPushButton::clicked, this, [this] {
    if (const RunRecordPtr run = selectedRun()) emit applyRequested(run);
  });
  connect(delete_, &QPushButton::clicked, this, &RunsPanel::deleteSelected);

  auto* layout = new QVBoxLayout(this);
  auto* top = new QHBoxLayout;
  top->addWidget(projectLabel_, 1);
  top->addWidget(open);
  layout->addLayout(top);
  layout->addWidget(table_, 3);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(apply_);
  buttons->addWidget(delete_);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  auto* choose = new QGridLayout;
  choose->addWidget(new QLabel(tr("A:"), this), 0, 0);
  choose->addWidget(a_, 0, 1);
  choose->addWidget(new QLabel(tr("B:"), this), 1, 0);
  choose->addWidget(b_, 1, 1);
  choose->setColumnStretch(1, 1);
  layout->addLayout(choose);
  layout->addWidget(scores_, 2);
}

void RunsPanel::openProject(const QString& dir) {
  project_ = QDir(dir).absolutePath();
  QDir().mkpath(project_);
  projectLabel_->setText(tr("Project: %1").arg(QDir::toNativeSeparators(project_)));
  projectLabel_->setToolTip(project_);
  runs_.clear();
  const ProjectRuns loaded = loadProjectRuns(project_.toStdString());
  for (const RunRecord& r : loaded.runs) runs_.push_back(std::make_shared<const RunRecord>(r));
  refill();
  const QSignalBlocker blockA(a_), blockB(b_);
  a_->setCurrentIndex(0);
  b_->setCurrentIndex(0);
  onChoice();
  if (!loaded.problems.empty()) {
    QStringList lines;
    for (const std::string& p : loaded.problems) lines << QString::fromStdString(p);
    emit problem(tr("Runs not loaded: %1").arg(lines.join("; ")));
  }
}

bool RunsPanel::addRun(RunRecord record, const QByteArray& thumbnailPng) {
  if (project_.isEmpty()) return false;
  try {
    saveRun(
        project_.toStdString(), record,
        std::string_view(thumbnailPng.constData(), static_cast<std::size_t>(thumbnailPng.size())));
  } catch (const std::exception& e) {
    emit problem(tr("The run was not saved: %1").arg(QString::fromUtf8(e.what())));
    return false;
  }
  const RunRecordPtr a = runA(), b = runB();
  runs_.push_back(std::make_shared<const RunRecord>(std::move(record)));
  refill();
  setA(a ? static_cast<int>(std::find(runs_.begin(), runs_.end(), a) - runs_.begin()) : -1);
  setB(b ? static_cast<int>(std::find(runs_.begin(), runs_.end(), b) - runs_.begin()) : -1);
  table_->selectRow(static_cast<int>(runs_.size()) - 1);
  return true;
}

void RunsPanel::refill() {
  table_->setRowCount(static_cast<int>(runs_.size()));
  const QDir folder(project_);
  for (int row = 0; row < static_cast<int>(runs_.size()); ++row) {
    const RunRecord& r = *runs_[static_cast<std::size_t>(row)];
    auto* thumb = new QTableWidgetItem;
    if (!r.thumbnail.empty()) {
      const QString file =
          QString::fromStdString(runFolder(project_.toStdString(), r.id).string()) + "/" +
          QString::fromStdString(r.thumbnail);
      thumb->setIcon(QIcon(QPixmap(file).scaled(kThumbWidth, kThumbHeight, Qt::KeepAspectRatio,
                                                Qt::SmoothTransformation)));
    }
    table_->setItem(row, 0, thumb);
    auto* label =
        new QTableWidgetItem(QString("#%1 %2").arg(row + 1).arg(QString::fromStdString(r.label())));
    label->setToolTip(QString::fromStdString(r.id));
    table_->setItem(row, 1, label);
    auto* dataset = new QTableWidgetItem(QString::fromStdString(r.datasetName));
    dataset->setToolTip(QString::fromStdString(r.dataset));
    table_->setItem(row, 2, new QTableWidgetItem(number(mainError(r), 4)));
    table_->setItem(row, 3, dataset);
    // "2026-12-16T13:40:02Z" shown as "12-16 13:40:02".
    const QString created = QString::fromStdString(r.createdUtc);
    table_->setItem(row, 4, new QTableWidgetItem(created.mid(5, 5) + " " + created.mid(11, 8)));
  }
  table_->resizeColumnsToContents();
  refillChoosers();
}

void RunsPanel::refillChoosers() {
  for (QComboBox* box : {a_, b_}) {
    const QSignalBlocker block(box);
    const int current = box->currentIndex();
    box->clear();
    box->addItem(QString::fromUtf8("\u2014"));
    for (std::size_t i = 0; i < runs_.size(); ++i)
      box->addItem(QString("#%1 %2 (%3)")
                       .arg(i + 1)
                       .arg(QString::fromStdString(runs_[i]->label()),
                            QString::fromStdString(runs_[i]->datasetName)));
    box->setCurrentIndex(current >= 0 && current < box->count() ? current : 0);
  }
}

void RunsPanel::setA(int index) {
  a_->setCurrentIndex(index >= 0 && index < static_cast<int>(runs_.size()) ? index + 1 : 0);
}
void RunsPanel::setB(int index) {
  b_->setCurrentIndex(index >= 0 && index < static_cast<int>(runs_.size()) ? index + 1 : 0);
}

RunRecordPtr RunsPanel::runA() const {
  const int i = a_->currentIndex() - 1;
  return i >= 0 && i < static_cast<int>(runs_.size()) ? runs_[static_cast<std::size_t>(i)]
                                                      : nullptr;
}
RunRecordPtr RunsPanel::runB() const {
  const int i = b_->currentIndex() - 1;
  return i >= 0 && i < static_cast<int>(runs_.size()) ? runs_[static_cast<std::size_t>(i)]
                                                      : nullptr;
}

RunRecordPtr RunsPanel::selectedRun() const {
  const int row = table_->currentRow();
  return row >= 0 && row < static_cast<int>(runs_.size()) ? runs_[static_cast<std::size_t>(row)]
                                                          : nullptr;
}

void RunsPanel::onChoice() {
  updateScores();
  emit comparisonChanged(runA(), runB());
}

void RunsPanel::updateScores() {
  const RunRecordPtr a = runA(), b = runB();
  scores_->setRowCount(0);
  if (!a && !b) return;
  auto addRow = [&](const QString& label, double va, double vb, int decimals) {
    if (!std::isfinite(va) && !std::isfinite(vb)) return;
    const int row = scores_->rowCount();
    scores_->insertRow(row);
    scores_->setVerticalHeaderItem(row, new QTableWidgetItem(label));
    scores_->setItem(row, 0, new QTableWidgetItem(number(va, decimals)));
    scores_->setItem(row, 1, new QTableWidgetItem(number(vb, decimals)));
    scores_->setItem(row, 2, new QTableWidgetItem(number(vb - va, decimals)));
  };
  const double nan = std::nan("");
  addRow(tr("seed"), a ? static_cast<double>(a->seed) : nan, b ? static_cast<double>(b->seed) : nan,
         0);
  const std::size_t engines =
      std::max(a ? a->engines.size() : std::size_t{0}, b ? b->engines.size() : std::size_t{0});
  for (std::size_t i = 0; i < engines; ++i) {
    const QString ea = engineOf(a, i), eb = engineOf(b, i);
    const QString engine = ea == eb || eb.isEmpty() ? ea : ea.isEmpty() ? eb : ea + " | " + eb;
    for (const ScoreRow& row : scoreRows())
      addRow(engine + ": " + row.label, a ? row.value(*a, i) : nan, b ? row.value(*b, i) : nan,
             row.decimals);
  }
  scores_->resizeRowsToContents();
}

void RunsPanel::deleteSelected() {
  const RunRecordPtr run = selectedRun();
  if (!run) return;
  try {
    deleteRun(project_.toStdString(), run->id);
  } catch (const std::exception& e) {
    emit problem(QString::fromUtf8(e.what()));
    return;
  }
  const RunRecordPtr a = runA() == run ? nullptr : runA(), b = runB() == run ? nullptr : runB();
  runs_.erase(std::find(runs_.begin(), runs_.end(), run));
  refill();
  const QSignalBlocker blockA(a_), blockB(b_);
  setA(a ? static_cast<int>(std::find(runs_.begin(), runs_.end(), a) - runs_.begin()) : -1);
  setB(b ? static_cast<int>(std::find(runs_.begin(), runs_.end(), b) - runs_.begin()) : -1);
  onChoice();
}

}  // namespace pfslam
