#include "cli/run_figures_option.h"

#include <cstdlib>
#include <iostream>

#include "common/error.h"

#ifdef PFSLAM_WITH_SCENE
#include "scene/history_recorder.h"
#include "scene/run_figures.h"
#endif

namespace pfslam::cli {

RunFiguresOption::RunFiguresOption(bool enabled) : enabled_(enabled) {
  if (!enabled_) return;
#ifndef PFSLAM_WITH_SCENE
  throw ConfigError("--figures needs a build with PFSLAM_BUILD_GUI=ON (VTK scene library)");
#else
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    throw ConfigError(
        "--figures renders with OpenGL and needs an X server: DISPLAY is not set "
        "(run under xvfb-run -a on a headless machine)");
#endif
}

void RunFiguresOption::wrap(std::vector<std::unique_ptr<SlamEngine>>& engines) {
  if (!enabled_) return;
#ifdef PFSLAM_WITH_SCENE
  for (auto& engine : engines) {
    auto history = std::make_shared<RunHistory>();
    engine = std::make_unique<HistoryRecorder>(std::move(engine), history);
    histories_.push_back(history);
  }
#endif
}

void RunFiguresOption::write([[maybe_unused]] RunSession& session,
                             [[maybe_unused]] const std::filesystem::path& out) const {
  if (!enabled_) return;
#ifdef PFSLAM_WITH_SCENE
  RunFigureInputs in;
  for (std::size_t i = 0; i < session.engineCount(); ++i) {
    const SnapshotPtr snapshot = session.engine(i).snapshot();
    const RunHistory* history = i < histories_.size() ? histories_[i].get() : nullptr;
    if (snapshot->engine == "dr") {
      in.compared = snapshot;
      in.comparedHistory = history;
    } else if (!in.primary) {
      in.primary = snapshot;
      in.primaryHistory = history;
    }
  }
  if (session.dataset()->groundTruth)
    in.groundTruth = std::make_shared<GroundTruth>(*session.dataset()->groundTruth);
  for (const auto& file : writeRunFigures(out, in)) std::cerr << "wrote " << file.string() << '\n';
#endif
}

}  // namespace pfslam::cli
