#include "runs/run_capture.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "common/error.h"
#include "data/dataset.h"
#include "slam/run_report.h"
#include "slam/run_session.h"
#include "slam/slam_options.h"

namespace pfslam {

ErrorSeries relationsErrorSeries(const std::vector<TimedPose>& trajectory,
                                 const std::vector<Relation>& relations, double origin) {
  ErrorSeries series;
  series.kind = "relations";
  if (trajectory.empty()) return series;
  const double last = trajectory.back().t;
  for (const Relation& r : relations) {
    if (std::max(r.t1, r.t2) > last + 1e-3) continue;  // not reached
    // One relation at a time through eval's metric (same matching and error).
    const RelationsError e = evaluateRelations(trajectory, std::vector<Relation>{r});
    if (e.scored == 0) continue;
    series.t.push_back(std::max(r.t1, r.t2) - origin);
    series.value.push_back(e.translation.mean);
  }
  return series;
}

ErrorSeries groundTruthErrorSeries(const std::vector<TimedPose>& trajectory,
                                   const GroundTruth& truth, double origin) {
  ErrorSeries series;
  series.kind = "groundTruth";
  const auto& poses = truth.poses;
  if (poses.empty()) return series;
  for (const TimedPose& p : trajectory) {
    if (p.t < poses.front().t || p.t > poses.back().t) continue;
    const auto it = std::lower_bound(poses.begin(), poses.end(), p.t,
                                     [](const TimedPose& q, double t) { return q.t < t; });
    Pose2 reference = it->pose;
    if (it != poses.begin()) {
      const TimedPose& a = *(it - 1);
      const double span = it->t - a.t;
      reference = interpolate(a.pose, it->pose, span > 0.0 ? (p.t - a.t) / span : 0.0);
    }
    series.t.push_back(p.t - origin);
    series.value.push_back(std::hypot(p.pose.x - reference.x, p.pose.y - reference.y));
  }
  return series;
}

std::string utcNowIso8601() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

RunRecord captureRun(const RunCaptureInputs& in) {
  if (!in.session || !in.options) throw Error("captureRun: no run session to record");
  const RunSession& session = *in.session;
  const Dataset& dataset = *session.dataset();
  const nlohmann::json report = buildRunReport(session, *in.options, in.preset, in.relations);
  RunRecord record;
  record.createdUtc = utcNowIso8601();
  record.dataset = in.datasetPath;
  record.datasetName = dataset.name;
  record.preset = in.preset;
  record.parameters = toJson(*in.options);
  record.seed = in.options->seed;
  record.timeBegin = in.timeBegin;
  record.timeEnd = in.timeEnd;
  const double origin = session.events().empty() ? 0.0 : session.events().front().t;
  for (std::size_t i = 0; i < session.engineCount(); ++i) {
    const SnapshotPtr snap = session.engine(i).snapshot();
    EngineRecord e;
    e.engine = snap->engine;
    e.trajectory = snap->trajectory;
    if (in.relations)
      e.error = relationsErrorSeries(e.trajectory, *in.relations, origin);
    else if (dataset.groundTruth)
      e.error = groundTruthErrorSeries(e.trajectory, *dataset.groundTruth, origin);
    const nlohmann::json& engine = report.at("engines").at(i);
    e.scores = engine.value("scores", nlohmann::json::object());
    e.wallSeconds = engine.value("wallSeconds", 0.0);
    record.engines.push_back(std::move(e));
  }
  return record;
}

}  // namespace pfslam
