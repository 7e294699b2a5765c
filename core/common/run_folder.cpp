#include "common/run_folder.h"

#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <vector>

#include "common/error.h"

namespace fs = std::filesystem;

namespace pfslam {
namespace {

bool processAlive(long pid) {
  if (pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// The pid after `prefix` in `name` ("…partial-1234" → 1234; "x.tmp.1234.5.png" → 1234);
// -1 when `name` does not start with prefix followed by digits.
long pidAfter(const std::string& name, const std::string& prefix) {
  if (!name.starts_with(prefix) || name.size() == prefix.size()) return -1;
  long pid = 0;
  std::size_t i = prefix.size();
  for (; i < name.size() && std::isdigit(static_cast<unsigned char>(name[i])); ++i) {
    pid = pid * 10 + (name[i] - '0');
    if (pid > 1L << 30) return -1;
  }
  return i == prefix.size() ? -1 : pid;
}

fs::path absoluteTarget(const fs::path& target) {
  fs::path p = fs::absolute(target).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();  // "runs/x/" → "runs/x"
  return p;
}

bool isEmptyFolder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec) && fs::is_empty(p, ec);
}

std::string reason(const std::error_code& ec) {
  return ec.message();
}

// ".<name><suffix>" (appended, not operator+: GCC 12 warns falsely on "." + string).
std::string hidden(const std::string& name, const std::string& suffix) {
  std::string s(1, '.');
  s.append(name).append(suffix);
  return s;
}

}  // namespace

bool RunFolder::isComplete(const fs::path& folder) {
  std::error_code ec;
  return fs::is_regular_file(folder / kMarker, ec);
}

std::size_t RunFolder::removeStale(const fs::path& target) {
  const fs::path t = absoluteTarget(target);
  const std::string name = t.filename().string();
  std::size_t removed = 0;
  std::error_code ec;
  const auto sweep = [&](const fs::path& dir, const std::vector<std::string>& prefixes) {
    if (!fs::is_directory(dir, ec)) return;
    std::vector<fs::path> stale;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string n = entry.path().filename().string();
      for (const std::string& prefix : prefixes) {
        const long pid = pidAfter(n, prefix);
        if (pid > 0 && pid != ::getpid() && !processAlive(pid)) stale.push_back(entry.path());
      }
    }
    for (const fs::path& p : stale) removed += fs::remove_all(p, ec) > 0 ? 1 : 0;
  };
  sweep(t.parent_path(), {hidden(name, ".partial-"), hidden(name, ".old-")});
  // Inside the target: merge-mode staging folders and temporaries of atomic writes.
  std::vector<std::string> inside = {".partial-"};
  if (fs::is_directory(t, ec)) {
    for (const auto& entry : fs::directory_iterator(t, ec)) {
      const std::string n = entry.path().filename().string();
      const auto tmp = n.find(".tmp.");
      if (n.starts_with(".") && tmp != std::string::npos) inside.push_back(n.substr(0, tmp + 5));
    }
  }
  sweep(t, inside);
  return removed;
}

RunFolder::RunFolder(fs::path target, bool force) : target_(absoluteTarget(target)) {
  removeStale(target_);
  std::error_code ec;
  const std::string pid = std::to_string(::getpid());
  const std::string shown = "--out " + target.string();
  const fs::path parent = target_.parent_path();
  if (fs::exists(target_, ec) && !fs::is_directory(target_, ec)) {
    throw ConfigError(shown + ": exists and is not a folder");
  }
  if (isComplete(target_) && !force) {
    throw ConfigError(shown + ": holds a complete run (report.json); pass --force to replace it");
  }
  if (isComplete(target_)) {
    mode_ = Mode::Replace;
  } else if (fs::is_directory(target_, ec) && !isEmptyFolder(target_)) {
    mode_ = Mode::Merge;
  }
  if (mode_ != Mode::Merge) fs::create_directories(parent, ec);
  staging_ = mode_ == Mode::Merge ? target_ / (".partial-" + pid)
                                  : parent / hidden(target_.filename().string(), ".partial-" + pid);
  fs::remove_all(staging_, ec);
  if (!fs::create_directory(staging_, ec)) {
    throw ConfigError(shown + ": cannot create the output folder '" + staging_.string() +
                      "': " + (ec ? reason(ec) : std::string("already exists")));
  }
}

RunFolder::~RunFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void RunFolder::commit() {
  std::error_code ec;
  switch (mode_) {
    case Mode::Rename:
      // An empty target (created by the caller or another run) is replaced atomically.
      fs::rename(staging_, target_, ec);
      if (ec && fs::is_directory(target_) && !isComplete(target_)) {
        mode_ = Mode::Merge;  // someone put files into the target meanwhile: merge
        break;
      }
      if (ec)
        throw Error("cannot move '" + staging_.string() + "' to '" + target_.string() +
                    "': " + reason(ec));
      committed_ = true;
      return;
    case Mode::Replace: {
      const fs::path old = target_.parent_path() / hidden(target_.filename().string(),
                                                          ".old-" + std::to_string(::getpid()));
      fs::rename(target_, old, ec);
      if (ec)
        throw Error("cannot move the previous run '" + target_.string() + "' aside: " + reason(ec));
      fs::rename(staging_, target_, ec);
      if (ec)
        throw Error("cannot move '" + staging_.string() + "' to '" + target_.string() +
                    "': " + reason(ec));
      committed_ = true;
      fs::remove_all(old, ec);
      return;
    }
    case Mode::Merge:
      break;
  }
  commitMerge();
}

void RunFolder::commitMerge() {
  std::error_code ec;
  fs::create_directories(target_, ec);
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(staging_, ec)) files.push_back(entry.path());
  const auto moveOne = [&](const fs::path& from) {
    fs::rename(from, target_ / from.filename(), ec);
    if (ec)
      throw Error("cannot move '" + from.string() + "' into '" + target_.string() +
                  "': " + reason(ec));
  };
  for (const fs::path& f : files) {
    if (f.filename() != kMarker) moveOne(f);
  }
  for (const fs::path& f : files) {
    if (f.filename() == kMarker) moveOne(f);  // the completion marker last
  }
  committed_ = true;
  fs::remove_all(staging_, ec);
}

}  // namespace pfslam
