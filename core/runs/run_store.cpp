#include "runs/run_store.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <system_error>

#include <unistd.h>

#include "common/atomic_file.h"
#include "common/error.h"
#include "export/tum_writer.h"
#include "io/tum_reader.h"

namespace pfslam {
namespace {

namespace fs = std::filesystem;
constexpr const char* kRecordFile = "run.json";

// "2026-12-16T13:40:02Z" + engines → "20261216-134002-pf-dr": safe as a folder name.
std::string baseId(const RunRecord& record) {
  std::string digits;
  for (char c : record.createdUtc)
    if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
  std::string id = digits.size() > 8 ? digits.substr(0, 8) + "-" + digits.substr(8) : digits;
  for (const EngineRecord& e : record.engines) {
    id += '-';
    for (char c : e.engine) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  return id.empty() ? std::string("run") : id;
}

bool present(const fs::path& p) {
  std::error_code error;
  return fs::exists(p, error);
}

}  // namespace

fs::path runFolder(const fs::path& project, const std::string& id) {
  return project / "runs" / id;
}

fs::path saveRun(const fs::path& project, RunRecord& record, std::string_view thumbnailPng) {
  const fs::path runs = project / "runs";
  std::error_code error;
  fs::create_directories(runs, error);
  if (error)
    throw Error(runs.string() + ": cannot create the project's runs folder: " + error.message());
  const std::string base = baseId(record);
  std::string id = base;
  for (int n = 2; present(runs / id); ++n) id = base + "-" + std::to_string(n);
  const fs::path staging = runs / ("." + id + ".partial-" + std::to_string(::getpid()));
  fs::remove_all(staging, error);
  fs::create_directories(staging, error);
  if (error) throw Error(staging.string() + ": cannot create: " + error.message());
  record.id = id;
  record.thumbnail = thumbnailPng.empty() ? std::string() : std::string("thumbnail.png");
  try {
    for (const EngineRecord& e : record.engines)
      writeTumTrajectory(staging / ("trajectory_" + e.engine + ".tum"), e.trajectory);
    if (!thumbnailPng.empty()) writeFileAtomically(staging / record.thumbnail, thumbnailPng);
    const std::string json = toJson(record).dump(1) + "\n";
    writeFileAtomically(staging / kRecordFile, json);  // last: the folder is complete
    fs::rename(staging, runs / id);
  } catch (...) {
    fs::remove_all(staging, error);
    throw;
  }
  return runs / id;
}

RunRecord loadRun(const fs::path& folder) {
  const fs::path file = folder / kRecordFile;
  std::ifstream in(file);
  if (!in) throw DataError(file.string() + ": cannot open");
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw DataError(file.string() + ": invalid JSON at byte " + std::to_string(e.byte));
  }
  RunRecord record = runRecordFromJson(document, file.string());
  if (record.id != folder.filename().string())
    throw DataError(file.string() + ": key 'id' (\"" + record.id + "\") does not name its folder");
  for (EngineRecord& e : record.engines) {
    const fs::path tum = folder / ("trajectory_" + e.engine + ".tum");
    if (!present(tum)) throw DataError(tum.string() + ": missing (named by " + file.string() + ")");
    e.trajectory = readTumTrajectory(tum);
  }
  if (!record.thumbnail.empty() && !present(folder / record.thumbnail)) record.thumbnail.clear();
  return record;
}

ProjectRuns loadProjectRuns(const fs::path& project) {
  ProjectRuns result;
  const fs::path runs = project / "runs";
  std::error_code error;
  if (!fs::is_directory(runs, error)) return result;
  for (const fs::directory_entry& entry : fs::directory_iterator(runs, error)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.front() == '.' || !entry.is_directory()) continue;
    if (!present(entry.path() / kRecordFile)) continue;  // not a run (or not complete)
    try {
      result.runs.push_back(loadRun(entry.path()));
    } catch (const std::exception& e) {
      result.problems.emplace_back(e.what());
    }
  }
  std::sort(result.runs.begin(), result.runs.end(), [](const RunRecord& a, const RunRecord& b) {
    return a.createdUtc != b.createdUtc ? a.createdUtc < b.createdUtc : a.id < b.id;
  });
  return result;
}

void deleteRun(const fs::path& project, const std::string& id) {
  const fs::path folder = runFolder(project, id);
  if (id.empty() || id.front() == '.' || id.find('/') != std::string::npos ||
      !present(folder / kRecordFile))
    throw Error(folder.string() + ": not a run of the project");
  std::error_code error;
  fs::remove_all(folder, error);
  if (error) throw Error(folder.string() + ": cannot remove: " + error.message());
}

}  // namespace pfslam
