#pragma once
// The figures of `pfslam sweep collect` (PNG + SVG, plot_canvas.h): the error against
// each varied option (every seed's run as a dot, mean ± std over seeds as a line with
// bars; other options pooled), a heat map of the mean error over the first two varied
// options, and a Pareto plot of mean error against mean wall time per setting (the
// non-dominated settings joined).
#include <filesystem>
#include <string>
#include <vector>

#include "sweep/sweep_results.h"

namespace pfslam::sweep {

// Writes the figures for `metric` into `dir`; returns the files written (PNG and SVG of
// each figure). Figures without data (no ok run, fewer than two varied options for the
// heat map) are left out.
std::vector<std::filesystem::path> writeSweepFigures(const std::vector<ResultRow>& rows,
                                                     const std::vector<SummaryRow>& summary,
                                                     const std::vector<std::string>& variedKeys,
                                                     const std::string& metric,
                                                     const std::filesystem::path& dir);

// The default figure metric: relations_trans_m when any run has it, else ate_rmse_m.
std::string defaultMetric(const std::vector<ResultRow>& rows);

}  // namespace pfslam::sweep
