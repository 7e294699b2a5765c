#pragma once
// Builds the RunRecord of a run that reached its end: the settings that define it and,
// per engine, its trajectory, error series and report scores (slam's buildRunReport, the
// same numbers as report.json of `pfslam run`).
#include <string>
#include <vector>

#include "eval/relations.h"
#include "runs/run_record.h"

namespace pfslam {

class RunSession;
struct GroundTruth;
struct SlamOptions;

struct RunCaptureInputs {
  const RunSession* session = nullptr;
  const SlamOptions* options = nullptr;
  std::string datasetPath;  // as opened ("demo")
  std::string preset;
  const std::vector<Relation>* relations = nullptr;  // may be null
  double timeBegin = 0.0;
  double timeEnd = -1.0;  // < 0: to the end
};

// `createdUtc` is stamped now. Throws Error when the session is missing.
RunRecord captureRun(const RunCaptureInputs& in);

// The error series of a trajectory: against the relations (one sample per relation
// scored, Kümmerle 2009) when given, else against the ground truth (one per pose, the
// true pose interpolated linearly in time), else empty. `origin`: the run's first event
// time (s), subtracted from the times.
ErrorSeries relationsErrorSeries(const std::vector<TimedPose>& trajectory,
                                 const std::vector<Relation>& relations, double origin);
ErrorSeries groundTruthErrorSeries(const std::vector<TimedPose>& trajectory,
                                   const GroundTruth& truth, double origin);

// ISO 8601 UTC time of now, seconds resolution ("2026-12-16T13:40:02Z").
std::string utcNowIso8601();

}  // namespace pfslam
