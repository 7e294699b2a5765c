#include "workbench/run_cost_guard.h"

#include <QMessageBox>
#include <algorithm>

#include "slam/memory_estimate.h"

namespace pfslam {
namespace {

std::vector<std::string> enginesOf(const RunSettings& s) {
  std::vector<std::string> engines{s.primaryEngine};
  if (!s.comparison().empty()) engines.push_back(s.comparison());
  return engines;
}

// Relative cost of one filter step: particles × window cells × yaw hypotheses (pf), or
// particles (rbpf); dead reckoning is free next to them.
double stepCost(const RunSettings& s) {
  double cost = 1.0;
  for (const std::string& e : enginesOf(s)) {
    const auto& c = s.slam.correlation;
    const double window = (2.0 * c.windowHalfCells + 1.0) * (2.0 * c.windowHalfCells + 1.0);
    if (e == "pf") cost += static_cast<double>(s.slam.filter.particles) * window * c.yawOffsets;
    if (e == "rbpf") cost += static_cast<double>(s.slam.rbpf.filter.particles) * 100.0;
  }
  return cost;
}

QString duration(double seconds) {
  if (seconds < 90.0) return QObject::tr("%1 s").arg(std::max(1.0, seconds), 0, 'f', 0);
  if (seconds < 5400.0) return QObject::tr("%1 min").arg(seconds / 60.0, 0, 'f', 0);
  return QObject::tr("%1 h").arg(seconds / 3600.0, 0, 'f', 1);
}

QString bytes(double b) {
  return QString::fromStdString(formatBytes(b));
}

}  // namespace

RunCost runCostOf(const RunSettings& next, const Dataset& dataset, const RunSettings& running,
                  const RunFramePtr& measured, double measuredEta) {
  RunCost cost;
  const MemoryEstimate estimate = estimateRunMemory(next.slam, enginesOf(next), dataset);
  cost.memoryBytes = estimate.totalBytes();
  cost.memoryLimit = defaultMemoryLimit();
  cost.drivingOption = QString::fromStdString(estimate.driving().option);
  if (measured && measuredEta >= 0.0 && measured->total > measured->done) {
    // Whole-run time of the run in progress, scaled by the step cost.
    const double left = static_cast<double>(measured->total - measured->done);
    const double whole = measuredEta * static_cast<double>(measured->total) / left;
    cost.slowdown = stepCost(next) / stepCost(running);
    cost.etaSeconds = whole * cost.slowdown;
  }
  return cost;
}

QString costText(const RunCost& cost) {
  QString text = QObject::tr("Memory \u2248 %1").arg(bytes(cost.memoryBytes));
  if (cost.memoryLimit > 0.0) text += QObject::tr(" of %1").arg(bytes(cost.memoryLimit));
  if (cost.etaSeconds >= 0.0)
    text += QObject::tr(" \u00b7 run \u2248 %1").arg(duration(cost.etaSeconds));
  return text;
}

bool confirmRunCost(QWidget* parent, const RunCost& cost) {
  QStringList why;
  if (cost.overMemory()) {
    why << QObject::tr(
               "It needs about %1 of memory, more than the limit of %2 (half of "
               "physical memory); most of it is driven by %3.")
               .arg(bytes(cost.memoryBytes), bytes(cost.memoryLimit), cost.drivingOption);
  }
  if (cost.longRun()) {
    why << QObject::tr("It will take about %1 at the speed measured so far.")
               .arg(duration(cost.etaSeconds));
  }
  return QMessageBox::question(parent, QObject::tr("Start a heavy run?"),
                               why.join("\n") + "\n\n" + QObject::tr("Start it anyway?"),
                               QMessageBox::Yes | QMessageBox::No,
                               QMessageBox::No) == QMessageBox::Yes;
}

}  // namespace pfslam
