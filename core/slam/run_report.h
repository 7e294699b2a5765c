#pragma once
// The report of a run (report.json of `pfslam run`): parameters, dataset summary,
// per-engine N_eff statistics, resampling count, timings per phase, wall time, × real
// time, rbpf's adaptive odometry prior (scale mean/max, updates above 1, offset variance)
// when it is on, and scores — relations error (Kümmerle 2009) when relations are given,
// ATE and map agreement when the dataset has ground truth (simulation).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/relations.h"
#include "slam/run_session.h"
#include "slam/slam_options.h"

namespace pfslam {

nlohmann::json relationsJson(const RelationsError& error);

// `relations` may be null. Engines are read through their snapshots.
nlohmann::json buildRunReport(const RunSession& session, const SlamOptions& options,
                              const std::string& preset, const std::vector<Relation>* relations);

}  // namespace pfslam
