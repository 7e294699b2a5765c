#include "sweep/sweep_plan.h"

#include <cstdio>
#include <fstream>
#include <set>

#include "common/atomic_file.h"
#include "common/error.h"
#include "slam/slam_options.h"

namespace pfslam::sweep {
namespace {

// The varied assignments of every grid point × sampled point, in order.
std::vector<nlohmann::json> variedPoints(const SweepSpec& spec) {
  std::vector<nlohmann::json> points{nlohmann::json::object()};
  for (const auto& axis : spec.axes) {
    std::vector<nlohmann::json> next;
    for (const auto& p : points) {
      for (const auto& v : axis.values) {
        nlohmann::json q = p;
        q[axis.key] = v;
        next.push_back(std::move(q));
      }
    }
    points = std::move(next);
  }
  if (spec.samples.empty()) return points;
  std::vector<nlohmann::json> withSamples;
  for (const auto& p : points) {
    for (const auto& sample : spec.samples) {
      nlohmann::json q = p;
      for (std::size_t k = 0; k < spec.sampledKeys.size(); ++k) q[spec.sampledKeys[k]] = sample[k];
      withSamples.push_back(std::move(q));
    }
  }
  return withSamples;
}

std::string describe(const SweepRun& r) {
  return r.dataset + " " + r.engine + " " + r.varied.dump() + " seed " + std::to_string(r.seed);
}

void validateRun(const SweepRun& r) {
  try {
    nlohmann::json doc = readPresetDocument(r.preset);
    for (const auto& item : r.options.items())
      applyOverride(doc, item.key() + "=" + item.value().dump());
    parseSlamOptions(doc);
  } catch (const ConfigError& e) {
    throw ConfigError("run " + describe(r) + ": " + e.what());
  }
}

}  // namespace

std::string fnv1a64Hex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV offset basis
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;  // FNV prime
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::json SweepRun::identity() const {
  // The preset is named by its file name, not its path: a spec moved keeps its ids.
  return {{"dataset", dataset},
          {"engine", engine},
          {"preset", std::filesystem::path(preset).filename().string()},
          {"options", options},
          {"seed", seed}};
}

std::vector<SweepRun> expandSweep(const SweepSpec& spec) {
  const auto points = variedPoints(spec);
  std::vector<SweepRun> runs;
  std::set<std::string> ids;
  for (const auto& d : spec.datasets) {
    for (const auto& engine : spec.engines) {
      for (const auto& point : points) {
        SweepRun base{"", d.name, d.source, d.preset, engine, spec.fixed, point, 1};
        for (const auto& item : point.items()) base.options[item.key()] = item.value();
        validateRun(base);
        for (const auto seed : spec.seeds) {
          SweepRun r = base;
          r.seed = seed;
          nlohmann::json identity = r.identity();
          if (spec.start) identity["start"] = *spec.start;
          if (spec.end) identity["end"] = *spec.end;
          r.id = fnv1a64Hex(identity.dump());
          if (ids.insert(r.id).second) runs.push_back(std::move(r));
        }
      }
    }
  }
  return runs;
}

std::vector<std::string> runArguments(const SweepRun& run, const SweepSpec& spec,
                                      const std::filesystem::path& runDir) {
  std::vector<std::string> args{"run",      run.source,      "--engine", run.engine,
                                "--preset", run.preset,      "--seed",   std::to_string(run.seed),
                                "--out",    runDir.string(), "--quiet"};
  for (const auto& item : run.options.items()) {
    args.push_back("--set");
    args.push_back(item.key() + "=" + item.value().dump());
  }
  char buf[64];
  if (spec.start) {
    std::snprintf(buf, sizeof buf, "%.17g", *spec.start);
    args.insert(args.end(), {"--start", buf});
  }
  if (spec.end) {
    std::snprintf(buf, sizeof buf, "%.17g", *spec.end);
    args.insert(args.end(), {"--end", buf});
  }
  return args;
}

std::vector<SweepRun> shardOf(const std::vector<SweepRun>& runs, std::size_t index,
                              std::size_t count) {
  if (count == 0 || index >= count)
    throw ConfigError("--shard " + std::to_string(index) + "/" + std::to_string(count) +
                      ": expected INDEX/COUNT with INDEX < COUNT");
  std::vector<SweepRun> out;
  for (std::size_t i = index; i < runs.size(); i += count) out.push_back(runs[i]);
  return out;
}

bool SweepLayout::done(const std::string& id) const {
  std::error_code ec;
  return std::filesystem::is_regular_file(report(id), ec);
}

void writePlan(const SweepLayout& layout, const SweepSpec& spec,
               const std::vector<SweepRun>& runs) {
  std::filesystem::create_directories(layout.root);
  writeFileAtomically(layout.spec(), spec.document.dump(2) + "\n");
  nlohmann::json plan = {{"variedKeys", spec.variedKeys()}, {"runs", nlohmann::json::array()}};
  for (const auto& r : runs) {
    plan["runs"].push_back({{"id", r.id},
                            {"dataset", r.dataset},
                            {"source", r.source},
                            {"preset", r.preset},
                            {"engine", r.engine},
                            {"options", r.options},
                            {"varied", r.varied},
                            {"seed", r.seed}});
  }
  writeFileAtomically(layout.plan(), plan.dump(1) + "\n");
}

SweepPlan readPlan(const SweepLayout& layout) {
  const auto file = layout.plan();
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": no sweep plan (is this a sweep folder?)");
  try {
    const auto doc = nlohmann::json::parse(in);
    SweepPlan plan;
    plan.variedKeys = doc.at("variedKeys").get<std::vector<std::string>>();
    for (const auto& r : doc.at("runs")) {
      plan.runs.push_back({r.at("id").get<std::string>(), r.at("dataset").get<std::string>(),
                           r.at("source").get<std::string>(), r.at("preset").get<std::string>(),
                           r.at("engine").get<std::string>(), r.at("options"), r.at("varied"),
                           r.at("seed").get<std::uint64_t>()});
    }
    return plan;
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(file.string() + ": invalid sweep plan: " + e.what());
  }
}

}  // namespace pfslam::sweep
