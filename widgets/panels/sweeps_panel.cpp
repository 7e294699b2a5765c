#include "panels/sweeps_panel.h"

#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QScrollArea>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QStandardItemModel>
#include <QTableView>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "sweep/sweep_figures.h"

namespace pfslam {
namespace {

// Metric columns of the table: name, the summary's statistic (0 mean, 1 std, 2 worst).
struct MetricColumn {
  const char* metric;
  int stat;
  const char* header;
};
const MetricColumn kColumns[] = {{"relations_trans_m", 0, "relations (m)"},
                                 {"relations_trans_m", 1, "± std"},
                                 {"relations_trans_m", 2, "worst (m)"},
                                 {"ate_rmse_m", 0, "ATE (m)"},
                                 {"ate_rmse_m", 1, "± std"},
                                 {"ate_rmse_m", 2, "worst (m)"},
                                 {"neff_mean", 0, "N_eff"},
                                 {"wall_s", 0, "wall (s)"},
                                 {"peak_rss_mib", 0, "RSS (MiB)"}};
constexpr int kSummaryRole = Qt::UserRole + 1;

QStandardItem* numberItem(double v) {
  auto* item = new QStandardItem;
  if (!std::isnan(v)) item->setData(v, Qt::DisplayRole);  // numeric sort
  item->setEditable(false);
  return item;
}

QStandardItem* textItem(const QString& s) {
  auto* item = new QStandardItem(s);
  item->setEditable(false);
  return item;
}

}  // namespace

SweepsPanel::SweepsPanel(QWidget* parent)
    : QWidget(parent),
      title_(new QLabel(tr("No sweep open: run `pfslam sweep SPEC --out DIR`, then open DIR."))),
      filter_(new QLineEdit),
      model_(new QStandardItemModel(this)),
      proxy_(new QSortFilterProxyModel(this)),
      table_(new QTableView),
      figures_(new QComboBox),
      figure_(new QLabel),
      useButton_(new QPushButton(tr("Use as parameters"))),
      replayButton_(new QPushButton(tr("Open run for replay"))) {
  auto* open = new QPushButton(tr("Open sweep folder…"));
  open->setObjectName("openSweep");
  filter_->setPlaceholderText(tr("Filter rows (any column contains)"));
  filter_->setClearButtonEnabled(true);
  proxy_->setSourceModel(model_);
  proxy_->setFilterKeyColumn(-1);
  proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
  table_->setModel(proxy_);
  table_->setSortingEnabled(true);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  title_->setWordWrap(true);
  figure_->setAlignment(Qt::AlignCenter);
  auto* scroll = new QScrollArea;
  scroll->setWidget(figure_);
  scroll->setWidgetResizable(true);
  auto* top = new QHBoxLayout;
  top->addWidget(open);
  top->addWidget(filter_, 1);
  auto* actions = new QHBoxLayout;
  actions->addWidget(useButton_);
  actions->addWidget(replayButton_);
  actions->addStretch();
  actions->addWidget(new QLabel(tr("Figure:")));
  actions->addWidget(figures_, 1);
  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(table_);
  split->addWidget(scroll);
  split->setSizes({200, 400});  // proportions: the figure gets two thirds of the height
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(title_);
  layout->addLayout(top);
  layout->addLayout(actions);
  layout->addWidget(split, 1);
  useButton_->setEnabled(false);
  replayButton_->setEnabled(false);
  connect(open, &QPushButton::clicked, this, &SweepsPanel::chooseFolder);
  connect(filter_, &QLineEdit::textChanged, proxy_, &QSortFilterProxyModel::setFilterFixedString);
  connect(figures_, &QComboBox::currentIndexChanged, this, &SweepsPanel::showFigure);
  connect(useButton_, &QPushButton::clicked, this, [this] { useSelectedAsParameters(); });
  connect(replayButton_, &QPushButton::clicked, this, [this] { replaySelected(); });
  connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
    const bool any = selectedSummary() >= 0;
    useButton_->setEnabled(any);
    replayButton_->setEnabled(any);
  });
}

void SweepsPanel::chooseFolder() {
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open sweep folder"), dir_);
  if (dir.isEmpty()) return;
  try {
    openSweep(dir);
  } catch (const std::exception& e) {
    emit sweepError(QString::fromUtf8(e.what()));
  }
}

void SweepsPanel::openSweep(const QString& dir) {
  const sweep::SweepLayout layout{dir.toStdString()};
  const sweep::SweepPlan plan = sweep::readPlan(layout);  // throws before anything changes
  dir_ = dir;
  variedKeys_ = plan.variedKeys;
  rows_ = sweep::readResults(plan.runs, layout);
  summary_ = sweep::summarize(rows_);
  scratch_ = std::make_unique<QTemporaryDir>();
  const auto files = sweep::writeSweepFigures(
      rows_, summary_, variedKeys_, sweep::defaultMetric(rows_), scratch_->path().toStdString());
  std::size_t ok = 0, failed = 0;
  for (const auto& r : rows_) ok += r.status == "ok", failed += r.status == "failed";
  title_->setText(tr("%1: %2 runs (%3 finished, %4 failed), %5 settings")
                      .arg(dir)
                      .arg(rows_.size())
                      .arg(ok)
                      .arg(failed)
                      .arg(summary_.size()));
  fillTable();
  figures_->blockSignals(true);
  figures_->clear();
  for (const auto& f : files) {
    if (f.extension() == ".png")
      figures_->addItem(QString::fromStdString(f.stem().string()),
                        QString::fromStdString(f.string()));
  }
  figures_->blockSignals(false);
  showFigure(figures_->count() ? 0 : -1);
}

void SweepsPanel::fillTable() {
  model_->clear();
  QStringList headers{tr("dataset"), tr("engine")};
  for (const auto& k : variedKeys_) headers << QString::fromStdString(k);
  headers << tr("runs") << tr("ok") << tr("failed");
  for (const auto& c : kColumns) headers << tr(c.header);
  model_->setHorizontalHeaderLabels(headers);
  for (std::size_t g = 0; g < summary_.size(); ++g) {
    const auto& s = summary_[g];
    QList<QStandardItem*> items{textItem(QString::fromStdString(s.dataset)),
                                textItem(QString::fromStdString(s.engine))};
    items.front()->setData(int(g), kSummaryRole);
    for (const auto& k : variedKeys_) {
      if (s.varied.contains(k) && s.varied[k].is_number()) {
        items << numberItem(s.varied[k].get<double>());
      } else {
        items << textItem(
            s.varied.contains(k) ? QString::fromStdString(sweep::valueText(s.varied[k])) : "");
      }
    }
    items << numberItem(double(s.runs)) << numberItem(double(s.ok)) << numberItem(double(s.failed));
    for (const auto& c : kColumns) {
      const std::size_t m = sweep::metricIndex(c.metric);
      items << numberItem(c.stat == 0 ? s.mean[m] : c.stat == 1 ? s.std[m] : s.worst[m]);
    }
    model_->appendRow(items);
  }
  // Columns of metrics no run has (relations on a simulated sweep) are hidden.
  for (int c = 0; c < model_->columnCount(); ++c) {
    bool any = model_->rowCount() == 0;
    for (int r = 0; r < model_->rowCount() && !any; ++r)
      any = !model_->item(r, c)->text().isEmpty();
    table_->setColumnHidden(c, !any);
  }
}

void SweepsPanel::showFigure(int index) {
  if (index < 0 || index >= figures_->count()) {
    figure_->setPixmap({});
    figure_->setText(tr("No figure: no finished run has an error to plot."));
    return;
  }
  // Fitted to the panel's width (the figures are 800 px wide), never enlarged.
  const QPixmap pixmap(figures_->itemData(index).toString());
  const int width = std::min(pixmap.width(), std::max(320, table_->width() - 8));
  figure_->setPixmap(pixmap.scaledToWidth(width, Qt::SmoothTransformation));
}

int SweepsPanel::selectedSummary() const {
  const auto rows = table_->selectionModel()->selectedRows();
  if (rows.isEmpty()) return -1;
  return proxy_->mapToSource(rows.front()).siblingAtColumn(0).data(kSummaryRole).toInt();
}

const sweep::SummaryRow* SweepsPanel::summaryAt(int row) const {
  const QModelIndex source = proxy_->mapToSource(proxy_->index(row, 0));
  if (!source.isValid()) return nullptr;
  return &summary_[std::size_t(source.data(kSummaryRole).toInt())];
}

bool SweepsPanel::useSelectedAsParameters() {
  const int g = selectedSummary();
  if (g < 0 || !scratch_) return false;
  try {
    const auto file = std::filesystem::path(scratch_->path().toStdString()) / "sweep_setting.json";
    const std::string metric = sweep::defaultMetric(rows_);
    writeFileAtomically(file, sweep::bestPreset(summary_[std::size_t(g)], metric).dump(2) + "\n");
    emit parametersRequested(QString::fromStdString(file.string()));
    return true;
  } catch (const std::exception& e) {
    emit sweepError(QString::fromUtf8(e.what()));
    return false;
  }
}

bool SweepsPanel::replaySelected() {
  const int g = selectedSummary();
  if (g < 0) return false;
  const sweep::SweepLayout layout{dir_.toStdString()};
  for (const auto& id : summary_[std::size_t(g)].runIds) {
    if (!layout.done(id)) continue;
    for (const auto& r : rows_) {
      if (r.run.id != id) continue;
      // The run's report holds its complete options (with its seed): that is the preset.
      try {
        std::ifstream in(layout.report(id));
        const auto report = nlohmann::json::parse(in);
        const auto file =
            std::filesystem::path(scratch_->path().toStdString()) / ("run_" + id + ".json");
        writeFileAtomically(file, report.at("parameters").dump(2) + "\n");
        emit replayRequested(QString::fromStdString(r.run.source),
                             QString::fromStdString(file.string()),
                             QString::fromStdString(r.run.engine));
        return true;
      } catch (const std::exception& e) {
        emit sweepError(QString::fromStdString(layout.report(id).string()) + ": " + e.what());
        return false;
      }
    }
  }
  emit sweepError(tr("No finished run in this row to replay."));
  return false;
}

}  // namespace pfslam
