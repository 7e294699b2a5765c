#include "sweep/sweep_results.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "common/atomic_file.h"
#include "common/error.h"
#include "slam/slam_options.h"

namespace pfslam::sweep {
namespace {

nlohmann::json readJsonFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return nullptr;
  return nlohmann::json::parse(in, nullptr, false);
}

double at(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* node = &j;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return kMissing;
    node = &(*node)[key];
  }
  return node->is_number() ? node->get<double>() : kMissing;
}

std::vector<double> metricsOf(const nlohmann::json& report, const nlohmann::json& process) {
  std::vector<double> m(metricNames().size(), kMissing);
  if (!report.is_object() || !report.contains("engines") || report["engines"].empty()) return m;
  const auto& e = report["engines"][0];
  const auto& s = e.contains("scores") ? e["scores"] : nlohmann::json::object();
  m[0] = at(s, {"relations", "translationM", "mean"});
  m[1] = at(s, {"relations", "rotationDeg", "mean"});
  m[2] = at(s, {"groundTruth", "ate", "rmse"});
  m[3] = at(s, {"groundTruth", "rpe", "transRmse"});
  m[4] = at(s, {"groundTruth", "rpe", "rotRmseDeg"});
  m[5] = at(e, {"neff", "mean"});
  m[6] = at(report, {"wallSeconds"});
  m[7] = at(process, {"cpuSeconds"});
  const double rss = at(process, {"peakRssKiB"});
  m[8] = std::isnan(rss) ? kMissing : rss / 1024.0;
  return m;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

template <class Row>
std::string variedFields(const Row& row, const std::vector<std::string>& keys,
                         const nlohmann::json& varied) {
  std::string out;
  for (const auto& k : keys) out += "," + csvField(varied.contains(k) ? valueText(varied[k]) : "");
  (void)row;
  return out;
}

}  // namespace

const std::vector<std::string>& metricNames() {
  static const std::vector<std::string> names{
      "relations_trans_m", "relations_rot_deg", "ate_rmse_m", "rpe_trans_rmse_m",
      "rpe_rot_rmse_deg",  "neff_mean",         "wall_s",     "cpu_s",
      "peak_rss_mib"};
  return names;
}

bool largerIsBetter(const std::string& metric) {
  return metric == "neff_mean";
}

std::size_t metricIndex(const std::string& metric) {
  const auto& names = metricNames();
  const auto it = std::find(names.begin(), names.end(), metric);
  if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw ConfigError("metric \"" + metric + "\": unknown (expected one of " + list + ")");
}

std::string valueText(const nlohmann::json& v) {
  return v.is_string() ? v.get<std::string>() : v.dump();
}

std::vector<ResultRow> readResults(const std::vector<SweepRun>& runs, const SweepLayout& layout) {
  std::vector<ResultRow> rows;
  rows.reserve(runs.size());
  for (const auto& run : runs) {
    ResultRow row{run, "pending", std::vector<double>(metricNames().size(), kMissing), 0, 0, ""};
    if (layout.done(run.id)) {
      const auto report = readJsonFile(layout.report(run.id));
      const auto process = readJsonFile(layout.process(run.id));
      row.metrics = metricsOf(report, process);
      row.status = report.is_discarded() ? "failed" : "ok";
      if (report.is_discarded()) row.stderrTail = "report.json is not valid JSON";
    } else if (std::filesystem::exists(layout.failure(run.id))) {
      const auto f = readJsonFile(layout.failure(run.id));
      row.status = "failed";
      if (f.is_object()) {
        row.exitStatus = f.value("exitStatus", -1);
        row.signal = f.value("signal", 0);
        row.stderrTail = f.value("stderrTail", std::string());
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<SummaryRow> summarize(const std::vector<ResultRow>& rows) {
  std::vector<SummaryRow> groups;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<std::vector<double>>> values;  // group → metric → ok values
  const std::size_t m = metricNames().size();
  for (const auto& r : rows) {
    const std::string key = r.run.dataset + "\n" + r.run.engine + "\n" + r.run.options.dump();
    auto [it, added] = index.try_emplace(key, groups.size());
    if (added) {
      SummaryRow g;
      g.dataset = r.run.dataset;
      g.engine = r.run.engine;
      g.preset = r.run.preset;
      g.options = r.run.options;
      g.varied = r.run.varied;
      groups.push_back(std::move(g));
      values.emplace_back(m);
    }
    SummaryRow& g = groups[it->second];
    ++g.runs;
    g.runIds.push_back(r.run.id);
    if (r.status == "failed") ++g.failed;
    if (r.status != "ok") continue;
    ++g.ok;
    for (std::size_t k = 0; k < m; ++k) {
      if (!std::isnan(r.metrics[k])) values[it->second][k].push_back(r.metrics[k]);
    }
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    auto& row = groups[g];
    row.mean.assign(m, kMissing);
    row.std.assign(m, kMissing);
    row.worst.assign(m, kMissing);
    for (std::size_t k = 0; k < m; ++k) {
      const auto& v = values[g][k];
      if (v.empty()) continue;
      double sum = 0.0;
      for (double x : v) sum += x;
      const double mean = sum / double(v.size());
      double sq = 0.0;
      for (double x : v) sq += (x - mean) * (x - mean);
      row.mean[k] = mean;
      row.std[k] = std::sqrt(sq / double(v.size()));  // population std over the seeds
      row.worst[k] = largerIsBetter(metricNames()[k]) ? *std::min_element(v.begin(), v.end())
                                                      : *std::max_element(v.begin(), v.end());
    }
  }
  return groups;
}

void writeResultsCsv(const std::filesystem::path& file, const std::vector<ResultRow>& rows,
                     const std::vector<std::string>& keys) {
  writeFileAtomically(file, [&](std::ostream& out) {
    out << "id,dataset,engine";
    for (const auto& k : keys) out << ',' << csvField(k);
    out << ",seed,status";
    for (const auto& n : metricNames()) out << ',' << n;
    out << ",exit_status,signal,stderr_tail\n";
    for (const auto& r : rows) {
      out << r.run.id << ',' << csvField(r.run.dataset) << ',' << r.run.engine
          << variedFields(r, keys, r.run.varied) << ',' << r.run.seed << ',' << r.status;
      for (double v : r.metrics) out << ',' << number(v);
      std::string tail =
          r.stderrTail.size() > 300 ? r.stderrTail.substr(r.stderrTail.size() - 300) : r.stderrTail;
      std::replace(tail.begin(), tail.end(), '\n', ' ');
      out << ',' << (r.status == "failed" ? std::to_string(r.exitStatus) : "") << ','
          << (r.signal ? std::to_string(r.signal) : "") << ',' << csvField(tail) << '\n';
    }
  });
}

void writeSummaryCsv(const std::filesystem::path& file, const std::vector<SummaryRow>& rows,
                     const std::vector<std::string>& keys) {
  writeFileAtomically(file, [&](std::ostream& out) {
    out << "dataset,engine";
    for (const auto& k : keys) out << ',' << csvField(k);
    out << ",runs,ok,failed";
    for (const auto& n : metricNames())
      out << ',' << n << "_mean," << n << "_std," << n << "_worst";
    out << '\n';
    for (const auto& g : rows) {
      out << csvField(g.dataset) << ',' << g.engine << variedFields(g, keys, g.varied) << ','
          << g.runs << ',' << g.ok << ',' << g.failed;
      for (std::size_t k = 0; k < g.mean.size(); ++k)
        out << ',' << number(g.mean[k]) << ',' << number(g.std[k]) << ',' << number(g.worst[k]);
      out << '\n';
    }
  });
}

std::size_t bestGroup(const std::vector<SummaryRow>& rows, const std::string& metric) {
  const std::size_t k = metricIndex(metric);
  const bool larger = largerIsBetter(metric);
  std::size_t best = rows.size();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double v = rows[i].mean[k];
    if (std::isnan(v)) continue;
    if (best == rows.size() || (larger ? v > rows[best].mean[k] : v < rows[best].mean[k])) best = i;
  }
  if (best == rows.size())
    throw ConfigError("--best " + metric + ": no finished run has this metric");
  return best;
}

nlohmann::json bestPreset(const SummaryRow& row, const std::string& metric) {
  nlohmann::json doc = readPresetDocument(row.preset);
  for (const auto& item : row.options.items())
    applyOverride(doc, item.key() + "=" + item.value().dump());
  nlohmann::json preset = toJson(parseSlamOptions(doc));
  const std::size_t k = metricIndex(metric);
  char mean[32];
  std::snprintf(mean, sizeof mean, "%.6g", row.mean[k]);
  preset["description"] = "sweep best by " + metric + " (mean " + mean + " over " +
                          std::to_string(row.ok) + " seeds): " + row.engine + " on " + row.dataset +
                          ", " + row.varied.dump();
  return preset;
}

}  // namespace pfslam::sweep
