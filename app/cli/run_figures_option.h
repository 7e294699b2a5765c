#pragma once
// `pfslam run --figures`: records each engine's per-step history during the run and
// writes the run figures (map.png/.svg/.pdf, comparison.png, neff.png, timing.png,
// error.png; widgets/scene/run_figures.h) into the output folder, rendered offscreen
// with the same scene code as the GUI. Needs a build with PFSLAM_BUILD_GUI=ON and an
// X server (DISPLAY; use xvfb-run on a headless machine).
#include <filesystem>
#include <memory>
#include <vector>

#include "slam/run_history.h"
#include "slam/run_session.h"
#include "slam/slam_engine.h"

namespace pfslam::cli {

class RunFiguresOption {
 public:
  // Throws ConfigError when enabled but figures cannot be made (no scene library in
  // this build, or no X display), before any work is done.
  explicit RunFiguresOption(bool enabled);
  // Wraps each engine so that its steps are recorded (no-op when disabled).
  void wrap(std::vector<std::unique_ptr<SlamEngine>>& engines);
  // Writes the figures of the finished session into `out` (no-op when disabled).
  void write(RunSession& session, const std::filesystem::path& out) const;

 private:
  bool enabled_;
  std::vector<std::shared_ptr<RunHistory>> histories_;
};

}  // namespace pfslam::cli
