#pragma once
// The project folder of the workbench: its finished runs, one folder each,
//   <project>/runs/<id>/run.json                 the record (run_record.h), written last
//   <project>/runs/<id>/trajectory_<engine>.tum  each engine's trajectory (TUM, as
//                                                `pfslam run` names them)
//   <project>/runs/<id>/thumbnail.png            a small picture of the final map
// Every file is written atomically (common/atomic_file.h) into a hidden staging folder
// (.<id>.partial-<pid>) that is renamed into place once complete, so a run folder is
// absent or whole; folders without run.json, hidden ones and stale staging folders are
// not runs. Reading reports bad run folders by name and keeps the others.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "runs/run_record.h"

namespace pfslam {

struct ProjectRuns {
  std::vector<RunRecord> runs;        // oldest first (by created time, then id)
  std::vector<std::string> problems;  // one message per run folder that could not be read
};

// Saves `record` (its id is chosen here: <UTC time>-<engines>[-n], unique in the
// project; record.id is set) with `thumbnailPng` (PNG bytes; empty = none). Returns the
// run's folder. Throws Error naming the file that could not be written.
std::filesystem::path saveRun(const std::filesystem::path& project, RunRecord& record,
                              std::string_view thumbnailPng = {});

// Reads one run folder (run.json and the TUM files it names). Throws DataError naming
// the file (and the key path or line).
RunRecord loadRun(const std::filesystem::path& runFolder);

// Every run of the project (none when the folder or its runs/ does not exist).
ProjectRuns loadProjectRuns(const std::filesystem::path& project);

// Removes a run's folder. Throws Error when `id` is not a run of the project.
void deleteRun(const std::filesystem::path& project, const std::string& id);

std::filesystem::path runFolder(const std::filesystem::path& project, const std::string& id);

}  // namespace pfslam
