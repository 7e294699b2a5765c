#pragma once
// ExportDialog: what to export (the map view or a plot), the file, its format (from
// the extension: .png, .svg, .pdf), the size in pixels and the PNG's DPI.
#include <QDialog>

#include "workbench/figure_exporter.h"

class QComboBox;
class QLineEdit;
class QSpinBox;

namespace pfslam {

class ExportDialog : public QDialog {
  Q_OBJECT
 public:
  explicit ExportDialog(QWidget* parent = nullptr);

  FigureRequest request() const;
  void setSource(FigureSource source);
  void setTarget(const QString& path);

  QComboBox* sourceBox() const { return source_; }
  QLineEdit* targetEdit() const { return target_; }
  QSpinBox* widthBox() const { return width_; }
  QSpinBox* heightBox() const { return height_; }
  QSpinBox* dpiBox() const { return dpi_; }

 private:
  void browse();

  QComboBox* source_;
  QLineEdit* target_;
  QSpinBox* width_;
  QSpinBox* height_;
  QSpinBox* dpi_;
};

}  // namespace pfslam
