// `pfslam eval TRAJ`: scores a TUM trajectory against relations (Kümmerle et al. 2009)
// or against a reference trajectory (ATE after SE(2) alignment, RPE).
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "common/error.h"
#include "eval/relations.h"
#include "eval/trajectory_metrics.h"
#include "io/tum_reader.h"

namespace pfslam::cli {
namespace {

struct EvalArgs {
  std::string trajectory;
  std::string relations;
  std::string reference;
  double tolerance = 1e-3;
  std::size_t delta = 1;
};

int evalCommand(const EvalArgs& a) {
  if (a.relations.empty() == a.reference.empty()) {
    throw ConfigError("eval: give exactly one of --relations FILE or --reference TRAJ");
  }
  const auto trajectory = readTumTrajectory(a.trajectory);
  if (!a.relations.empty()) {
    const RelationsError e = evaluateRelations(trajectory, readRelations(a.relations), a.tolerance);
    std::cout << "relations scored " << e.scored << ", unmatched " << e.unmatched << "\n"
              << "translation " << e.translation.mean << " ± " << e.translation.std << " m\n"
              << "rotation " << e.rotation.mean << " ± " << e.rotation.std << " deg\n"
              << "translation² " << e.translationSquared.mean << " ± " << e.translationSquared.std
              << " m²\n"
              << "rotation² " << e.rotationSquared.mean << " ± " << e.rotationSquared.std
              << " deg²\n";
    return e.scored > 0 ? 0 : 1;
  }
  const TrajectoryError e =
      compareTrajectories(trajectory, readTumTrajectory(a.reference), a.delta, a.tolerance);
  std::cout << "pairs " << e.pairs << "\n"
            << "ATE rmse " << e.ateRmse << " m, mean " << e.ate.mean << " ± " << e.ate.std << " m\n"
            << "RPE (delta " << a.delta << ") trans rmse " << e.rpeTransRmse << " m, rot rmse "
            << e.rpeRotRmseDeg << " deg\n"
            << "alignment " << e.alignment.x << ' ' << e.alignment.y << ' ' << e.alignment.theta
            << "\n";
  return e.pairs > 0 ? 0 : 1;
}

}  // namespace

void registerEvalCommand(CLI::App& app, int& exitCode) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* eval =
      app.add_subcommand("eval", "Score a TUM trajectory against relations or a reference");
  eval->add_option("trajectory", args->trajectory, "TUM trajectory file")->required();
  eval->add_option("--relations", args->relations,
                   "Relations file (t1 t2 dx dy dz droll dpitch dyaw)");
  eval->add_option("--reference", args->reference, "Reference TUM trajectory");
  eval->add_option("--tolerance", args->tolerance, "Time-stamp matching tolerance, seconds")
      ->capture_default_str();
  eval->add_option("--delta", args->delta, "RPE pose spacing, in poses")->capture_default_str();
  eval->callback([args, &exitCode] { exitCode = evalCommand(*args); });
}

}  // namespace pfslam::cli
