#include "runs/run_record.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "common/error.h"

namespace pfslam {
namespace {

using nlohmann::json;

// The value at `key` of `object`, converted to T; a DataError names the source and the
// key path when it is missing or of another type.
template <typename T>
T field(const json& object, const std::string& key, const std::string& path,
        const std::string& source) {
  const std::string where = path.empty() ? key : path + "." + key;
  if (!object.is_object() || !object.contains(key))
    throw DataError(source + ": missing key '" + where + "'");
  try {
    return object.at(key).get<T>();
  } catch (const json::exception&) {
    throw DataError(source + ": key '" + where + "' has the wrong type (" +
                    object.at(key).type_name() + ")");
  }
}

json seriesJson(const ErrorSeries& s) {
  return {{"kind", s.kind}, {"t", s.t}, {"value", s.value}};
}

ErrorSeries seriesFromJson(const json& j, const std::string& path, const std::string& source) {
  ErrorSeries s;
  s.kind = field<std::string>(j, "kind", path, source);
  s.t = field<std::vector<double>>(j, "t", path, source);
  s.value = field<std::vector<double>>(j, "value", path, source);
  if (s.t.size() != s.value.size())
    throw DataError(source + ": '" + path + ".t' and '" + path + ".value' differ in length (" +
                    std::to_string(s.t.size()) + " vs " + std::to_string(s.value.size()) + ")");
  return s;
}

}  // namespace

std::string RunRecord::label() const {
  std::ostringstream out;
  for (std::size_t i = 0; i < engines.size(); ++i)
    out << (i == 0 ? "" : " vs ") << engines[i].engine;
  out << ", seed " << seed;
  return out.str();
}

double RunRecord::score(std::size_t i, const std::string& path) const {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  if (i >= engines.size()) return kNone;
  const json* node = &engines[i].scores;
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t end = std::min(path.find('/', begin), path.size());
    const std::string key = path.substr(begin, end - begin);
    if (!node->is_object() || !node->contains(key)) return kNone;
    node = &(*node)[key];
    begin = end + 1;
  }
  return node->is_number() ? node->get<double>() : kNone;
}

json toJson(const RunRecord& r) {
  json engines = json::array();
  for (const EngineRecord& e : r.engines)
    engines.push_back({{"engine", e.engine},
                       {"trajectory", "trajectory_" + e.engine + ".tum"},
                       {"poses", e.trajectory.size()},
                       {"error", seriesJson(e.error)},
                       {"scores", e.scores},
                       {"wallSeconds", e.wallSeconds}});
  return {{"format", "pfslam-run"},
          {"version", 1},
          {"id", r.id},
          {"created", r.createdUtc},
          {"dataset", r.dataset},
          {"datasetName", r.datasetName},
          {"preset", r.preset},
          {"parameters", r.parameters},
          {"seed", r.seed},
          {"timeBegin", r.timeBegin},
          {"timeEnd", r.timeEnd},
          {"thumbnail", r.thumbnail},
          {"engines", engines}};
}

RunRecord runRecordFromJson(const json& j, const std::string& source) {
  if (!j.is_object()) throw DataError(source + ": expected a JSON object");
  if (field<std::string>(j, "format", "", source) != "pfslam-run")
    throw DataError(source + ": key 'format' is not \"pfslam-run\"");
  if (const int version = field<int>(j, "version", "", source); version != 1)
    throw DataError(source + ": unsupported version " + std::to_string(version) +
                    " (this workbench reads version 1)");
  RunRecord r;
  r.id = field<std::string>(j, "id", "", source);
  r.createdUtc = field<std::string>(j, "created", "", source);
  r.dataset = field<std::string>(j, "dataset", "", source);
  r.datasetName = field<std::string>(j, "datasetName", "", source);
  r.preset = field<std::string>(j, "preset", "", source);
  r.parameters = field<json>(j, "parameters", "", source);
  if (!r.parameters.is_object()) throw DataError(source + ": key 'parameters' is not an object");
  r.seed = field<std::uint64_t>(j, "seed", "", source);
  r.timeBegin = field<double>(j, "timeBegin", "", source);
  r.timeEnd = field<double>(j, "timeEnd", "", source);
  r.thumbnail = field<std::string>(j, "thumbnail", "", source);
  const json engines = field<json>(j, "engines", "", source);
  if (!engines.is_array() || engines.empty())
    throw DataError(source + ": key 'engines' is not a non-empty array");
  for (std::size_t i = 0; i < engines.size(); ++i) {
    const std::string path = "engines[" + std::to_string(i) + "]";
    EngineRecord e;
    e.engine = field<std::string>(engines[i], "engine", path, source);
    e.error =
        seriesFromJson(field<json>(engines[i], "error", path, source), path + ".error", source);
    e.scores = field<json>(engines[i], "scores", path, source);
    e.wallSeconds = field<double>(engines[i], "wallSeconds", path, source);
    r.engines.push_back(std::move(e));
  }
  return r;
}

}  // namespace pfslam
