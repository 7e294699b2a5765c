#include "slam/run_report.h"

#include "common/version.h"
#include "eval/map_agreement.h"
#include "eval/trajectory_metrics.h"

namespace pfslam {
namespace {

nlohmann::json meanStdJson(const MeanStd& m) {
  return {{"mean", m.mean}, {"std", m.std}};
}

nlohmann::json datasetJson(const Dataset& d, const RunSession& session) {
  nlohmann::json j = {{"name", d.name},
                      {"format", d.format},
                      {"source", d.sourcePath},
                      {"scans", d.scans.size()},
                      {"odometry", d.odometry.size()},
                      {"wheelTicks", d.wheelTicks.size()},
                      {"imu", d.imu.size()},
                      {"rgbd", d.rgbd.size()},
                      {"stereo", d.stereo.size()},
                      {"events", session.events().size()},
                      {"durationSeconds", session.datasetSecondsProcessed()},
                      {"groundTruth", d.groundTruth.has_value()}};
  if (!d.scans.empty()) j["beamsPerScan"] = d.scans.front().ranges.size();
  return j;
}

nlohmann::json engineJson(const EngineRunStats& s, const Snapshot& snap, double datasetSeconds) {
  nlohmann::json j = {
      {"engine", s.engine},
      {"steps", s.steps},
      {"scanUpdates", s.scanUpdates},
      {"resamples", s.resamples},
      {"neff", {{"min", s.neffMin}, {"mean", s.neffMean}, {"max", s.neffMax}}},
      {"timingsMs",
       {{"predict", s.predictMs},
        {"update", s.updateMs},
        {"map", s.mapMs},
        {"resample", s.resampleMs},
        {"texture", s.textureMs}}},
      {"wallSeconds", s.wallSeconds},
      {"timesRealTime", s.wallSeconds > 0.0 ? datasetSeconds / s.wallSeconds : 0.0},
      {"finalPose", {snap.bestPose.x, snap.bestPose.y, snap.bestPose.theta}},
      {"map", snap.grid ? nlohmann::json{{"width", snap.grid->width},
                                         {"height", snap.grid->height},
                                         {"resolution", snap.grid->resolution},
                                         {"origin", {snap.grid->originX, snap.grid->originY}}}
                        : nlohmann::json()}};
  if (s.priorUpdates > 0)  // rbpf with rbpf.adaptivePrior on
    j["adaptivePrior"] = {{"updates", s.priorUpdates},
                          {"scaleMean", s.priorScaleMean},
                          {"scaleMax", s.priorScaleMax},
                          {"updatesGrown", s.priorGrownUpdates},
                          {"offsetVariance", s.offsetVariance}};
  return j;
}

nlohmann::json groundTruthScores(const GroundTruth& truth, const Snapshot& snap) {
  const TrajectoryError te = compareTrajectories(snap.trajectory, truth.poses);
  nlohmann::json j = {
      {"ate",
       {{"pairs", te.pairs}, {"rmse", te.ateRmse}, {"mean", te.ate.mean}, {"std", te.ate.std}}},
      {"rpe", {{"transRmse", te.rpeTransRmse}, {"rotRmseDeg", te.rpeRotRmseDeg}}}};
  if (snap.grid && !truth.occupancy.empty()) {
    const MapAgreement m = compareMaps(*snap.grid, truth, te.alignment);
    j["map"] = {{"knownCells", m.knownCells},
                {"accuracy", m.accuracy},
                {"occupiedPrecision", m.occupiedPrecision},
                {"occupiedRecall", m.occupiedRecall}};
  }
  return j;
}

}  // namespace

nlohmann::json relationsJson(const RelationsError& e) {
  return {{"scored", e.scored},
          {"unmatched", e.unmatched},
          {"translationM", meanStdJson(e.translation)},
          {"rotationDeg", meanStdJson(e.rotation)},
          {"translationSquaredM2", meanStdJson(e.translationSquared)},
          {"rotationSquaredDeg2", meanStdJson(e.rotationSquared)}};
}

nlohmann::json buildRunReport(const RunSession& session, const SlamOptions& options,
                              const std::string& preset, const std::vector<Relation>* relations) {
  const Dataset& d = *session.dataset();
  const double seconds = session.datasetSecondsProcessed();
  nlohmann::json report = {
      {"version", versionString()},
      {"preset", preset},
      {"parameters", toJson(options)},
      {"dataset", datasetJson(d, session)},
      {"wallSeconds", session.wallSeconds()},
      {"timesRealTime", session.wallSeconds() > 0.0 ? seconds / session.wallSeconds() : 0.0},
      {"engines", nlohmann::json::array()}};
  for (std::size_t i = 0; i < session.engineCount(); ++i) {
    const SnapshotPtr snap = session.engine(i).snapshot();
    nlohmann::json e = engineJson(session.stats(i), *snap, seconds);
    nlohmann::json scores = nlohmann::json::object();
    if (relations)
      scores["relations"] = relationsJson(evaluateRelations(snap->trajectory, *relations));
    if (d.groundTruth) scores["groundTruth"] = groundTruthScores(*d.groundTruth, *snap);
    e["scores"] = scores;
    report["engines"].push_back(e);
  }
  return report;
}

}  // namespace pfslam
