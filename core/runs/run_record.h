#pragma once
// RunRecord: one finished run of the workbench, as its Runs panel keeps it — what
// defines it (dataset, preset, every option as the preset JSON of slam's toJson, seed,
// time range, engines) and what came out (each engine's trajectory, its error series
// and scores as in report.json, the wall time). Plain data, no Qt; JSON conversion here,
// files in run_store.h.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/pose2.h"

namespace pfslam {

// An engine's error over the run: kind "groundTruth" (position error against the
// simulator's true pose at each scan, m) or "relations" (translational error of each
// relation scored, Kümmerle et al. 2009, m, at the relation's later time stamp); empty
// kind = no reference. Times in seconds since the run's first event.
struct ErrorSeries {
  std::string kind;
  std::vector<double> t;      // s
  std::vector<double> value;  // m
};

struct EngineRecord {
  std::string engine;                 // "dr", "pf", "rbpf"
  std::vector<TimedPose> trajectory;  // one pose per scan (map frame, m, rad)
  ErrorSeries error;
  // report.json's "scores" of this engine: {"relations": {...}} and/or
  // {"groundTruth": {"ate": ..., "rpe": ..., "map": ...}}; may be empty.
  nlohmann::json scores = nlohmann::json::object();
  double wallSeconds = 0.0;
};

struct RunRecord {
  std::string id;          // folder name in the project's runs/ (set by the store)
  std::string createdUtc;  // ISO 8601, e.g. "2026-12-16T13:40:02Z"
  std::string dataset;     // path as opened ("demo" for the built-in world)
  std::string datasetName;
  std::string preset;         // preset file applied ("carmen.json"), may be empty
  nlohmann::json parameters;  // every option (slam's toJson(SlamOptions))
  std::uint64_t seed = 1;
  double timeBegin = 0.0;             // s after the dataset's first stamp
  double timeEnd = -1.0;              // s; < 0 = to the end
  std::vector<EngineRecord> engines;  // the primary engine first
  std::string thumbnail;              // file name in the run's folder; empty = none

  // "pf vs dr, seed 1" style summary of the engines and seed.
  std::string label() const;
  // A score of engine `i` by key path in its scores ("relations/translationM/mean",
  // "groundTruth/ate/rmse"); NaN when absent.
  double score(std::size_t i, const std::string& path) const;
};

using RunRecordPtr = std::shared_ptr<const RunRecord>;

// run.json's document (trajectories are kept in TUM files, not in the JSON).
nlohmann::json toJson(const RunRecord& record);
// Reads run.json's document; trajectories are left empty. Throws DataError naming
// `source` and the key path of a missing or mistyped field.
RunRecord runRecordFromJson(const nlohmann::json& document, const std::string& source);

}  // namespace pfslam
