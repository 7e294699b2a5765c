#pragma once
// RunCost: what a run with new settings will cost before it starts — the memory
// estimate (slam/memory_estimate.h) against the limit (half of physical memory, as
// `pfslam run --max-memory`), and the wall-clock time scaled from the run in progress
// (the particle filter's step is linear in particles × correlation window cells × yaw
// hypotheses). The Parameters panel shows costText(); the window asks confirmRunCost()
// before it starts a run whose cost isHeavy().
#include <QString>

#include "data/dataset.h"
#include "workbench/run_frame.h"
#include "workbench/run_settings.h"

class QWidget;

namespace pfslam {

struct RunCost {
  double memoryBytes = 0.0;
  double memoryLimit = 0.0;  // bytes; 0 = unknown
  QString drivingOption;     // the option behind most of the memory
  double etaSeconds = -1.0;  // whole run; -1 = unknown (nothing measured yet)
  double slowdown = 1.0;     // step cost of the new settings / the running ones
  // Asked about beyond 10 minutes when the change at least doubles the work (a run that
  // was already long is not asked about at every edit).
  static constexpr double kLongRunSeconds = 600.0;
  static constexpr double kAskSlowdown = 2.0;

  bool overMemory() const { return memoryLimit > 0.0 && memoryBytes > memoryLimit; }
  bool longRun() const { return etaSeconds > kLongRunSeconds && slowdown >= kAskSlowdown; }
  bool isHeavy() const { return overMemory() || longRun(); }
};

// `measured` is the frame of the run in progress with `measuredEta` its remaining
// seconds (SessionController::etaSeconds(), −1 when not running); `running` its settings.
RunCost runCostOf(const RunSettings& next, const Dataset& dataset, const RunSettings& running,
                  const RunFramePtr& measured, double measuredEta);

// "Memory ≈ 38.4 MB of 12.0 GB · run ≈ 2 min".
QString costText(const RunCost& cost);

// Asks (a modal question naming memory, limit, option and duration) whether to start
// a heavy run; true = start.
bool confirmRunCost(QWidget* parent, const RunCost& cost);

}  // namespace pfslam
