#pragma once
// `pfslam sweep collect`: the sweep folder as tables — one row per run (ids, varied
// options, seed, errors, N_eff mean, wall, CPU, peak RSS, status) and one per setting
// grouped over seeds (mean, std, worst) — and the best setting as a preset.
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/sweep_plan.h"

namespace pfslam::sweep {

// Metric columns, in table order. Units: metres, degrees, seconds, MiB. Errors are of
// the run's engine: relations (Kümmerle 2009) when the log has them, ATE/RPE against
// ground truth (simulation).
const std::vector<std::string>& metricNames();
// Whether a larger value is better (neff_mean); errors, time and memory: smaller.
bool largerIsBetter(const std::string& metric);

inline constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

struct ResultRow {
  SweepRun run;
  std::string status;           // "ok", "failed" or "pending"
  std::vector<double> metrics;  // per metricNames(); NaN when absent
  int exitStatus = 0, signal = 0;
  std::string stderrTail;
};

struct SummaryRow {
  std::string dataset, engine, preset;
  nlohmann::json options, varied;
  std::size_t runs = 0, ok = 0, failed = 0;
  std::vector<double> mean, std, worst;  // per metricNames() over the ok seeds
  std::vector<std::string> runIds;
};

std::vector<ResultRow> readResults(const std::vector<SweepRun>& runs, const SweepLayout& layout);
// Groups over seeds, in the order groups first appear.
std::vector<SummaryRow> summarize(const std::vector<ResultRow>& rows);

// Writes results.csv / summary.csv atomically (columns: see the .cpp's headers).
void writeResultsCsv(const std::filesystem::path& file, const std::vector<ResultRow>& rows,
                     const std::vector<std::string>& variedKeys);
void writeSummaryCsv(const std::filesystem::path& file, const std::vector<SummaryRow>& rows,
                     const std::vector<std::string>& variedKeys);

// Index of the group with the best mean `metric` among groups with at least one ok run;
// throws ConfigError for an unknown metric or when no group has a value.
std::size_t bestGroup(const std::vector<SummaryRow>& rows, const std::string& metric);
// The group's options applied to its base preset, as a complete preset document
// (loadable by `pfslam run --preset FILE` and the workbench's Load preset).
nlohmann::json bestPreset(const SummaryRow& row, const std::string& metric);

// A varied value as table text: numbers as JSON writes them, strings without quotes.
std::string valueText(const nlohmann::json& v);
// The index of `metric` in metricNames(); throws ConfigError naming the known ones.
std::size_t metricIndex(const std::string& metric);

}  // namespace pfslam::sweep
