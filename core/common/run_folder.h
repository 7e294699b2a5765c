#pragma once
// RunFolder: crash-consistent output folders (`pfslam run --out DIR`). Each file is
// already written atomically (atomic_file.h); RunFolder makes the folder a whole:
//  * The run writes into a staging folder created before any computation (which also
//    checks that DIR's parent is writable before the run starts):
//      DIR absent or empty:  <parent>/.<name>.partial-<pid>/, renamed to DIR by commit()
//                            (rename(2) replaces an empty folder atomically), so DIR is
//                            either absent/empty or holds a complete run — never a part;
//      DIR holds a complete run (report.json) and force: the same staging folder; commit()
//                            moves the old DIR aside to <parent>/.<name>.old-<pid>, renames
//                            the new one into place and deletes the old one;
//      DIR holds other files but no report.json (e.g. a log the caller put there):
//                            DIR/.partial-<pid>/; commit() moves its files into DIR with
//                            report.json last.
//  * report.json is the completion marker in every case: a folder holds a complete run
//    exactly when it has report.json (sweeps skip such runs; see DESIGN.md, Sweeps).
//  * Without force, a DIR that holds a complete run is refused (ConfigError) before
//    anything is computed.
//  * Staging folders and atomic-write temporaries (".x.tmp.<pid>.*") whose process is
//    gone are removed when the next run opens the same DIR.
#include <filesystem>
#include <string>

namespace pfslam {

class RunFolder {
 public:
  static constexpr const char* kMarker = "report.json";

  // Prepares the staging folder for `target`. Throws ConfigError when the target holds a
  // complete run and !force, or when the staging folder cannot be created (unwritable
  // parent, a file in the way).
  RunFolder(std::filesystem::path target, bool force);
  // Removes the staging folder unless commit() ran.
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

  // Where the run writes its files (report.json last, or let commit() order them).
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }
  // Moves the staged run into place (see above). Throws Error when a rename fails (the
  // staged files are kept for inspection in that case).
  void commit();

  // True when `folder` holds a complete run (its report.json exists).
  static bool isComplete(const std::filesystem::path& folder);
  // Removes stale staging folders of `target` and stale temporaries inside it; returns
  // how many entries were removed.
  static std::size_t removeStale(const std::filesystem::path& target);

 private:
  enum class Mode { Rename, Replace, Merge };
  void commitMerge();

  std::filesystem::path target_, staging_;
  Mode mode_ = Mode::Rename;
  bool committed_ = false;
};

}  // namespace pfslam
