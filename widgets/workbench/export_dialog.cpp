#include "workbench/export_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

#include "panels/form_fields.h"

namespace pfslam {

ExportDialog::ExportDialog(QWidget* parent)
    : QDialog(parent), source_(new QComboBox(this)), target_(new QLineEdit(this)) {
  setWindowTitle(tr("Export figure"));
  source_->addItem(tr("Map view (as shown)"), static_cast<int>(FigureSource::MapView));
  source_->addItem(tr("N_eff over time"), static_cast<int>(FigureSource::Neff));
  source_->addItem(tr("Weight histogram"), static_cast<int>(FigureSource::Weights));
  source_->addItem(tr("Time per step"), static_cast<int>(FigureSource::Timing));
  source_->addItem(tr("Error against ground truth"), static_cast<int>(FigureSource::Error));
  width_ =
      makeIntField({16, 16384, 100, tr(" px"), tr("Width of the figure in pixels")}, 1600, this);
  height_ =
      makeIntField({16, 16384, 100, tr(" px"), tr("Height of the figure in pixels")}, 1200, this);
  dpi_ = makeIntField({30, 1200, 10, tr(" dpi"),
                       tr("Resolution recorded in the PNG (pixels per inch): sets the printed "
                          "size, not the pixel count")},
                      150, this);
  target_->setToolTip(tr("The file: .png (raster), .svg or .pdf (vector lines and text)"));
  target_->setText(QDir::home().filePath("pfslam-figure.png"));
  auto* browse = new QPushButton(tr("Browse…"), this);
  connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
  auto* fileRow = new QHBoxLayout;
  fileRow->addWidget(target_, 1);
  fileRow->addWidget(browse);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* form = new QFormLayout(this);
  form->addRow(tr("Figure"), source_);
  form->addRow(tr("File"), fileRow);
  form->addRow(tr("Width"), width_);
  form->addRow(tr("Height"), height_);
  form->addRow(tr("PNG resolution"), dpi_);
  form->addRow(buttons);
}

void ExportDialog::browse() {
  const QString file = QFileDialog::getSaveFileName(
      this, tr("Export figure"), target_->text(),
      tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"));
  if (!file.isEmpty()) target_->setText(file);
}

FigureRequest ExportDialog::request() const {
  FigureRequest r;
  r.source = static_cast<FigureSource>(source_->currentData().toInt());
  r.target = target_->text().toStdString();
  r.format = formatForPath(r.target, FigureFormat::Png);
  r.width = width_->value();
  r.height = height_->value();
  r.dpi = dpi_->value();
  return r;
}

void ExportDialog::setSource(FigureSource source) {
  source_->setCurrentIndex(source_->findData(static_cast<int>(source)));
}

void ExportDialog::setTarget(const QString& path) {
  target_->setText(path);
}

}  // namespace pfslam
