#include "sweep/sweep_workers.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/atomic_file.h"

namespace pfslam::sweep {
namespace {

std::filesystem::path workersDir(const SweepLayout& layout) {
  return layout.root / "workers";
}

// Whether another process holds the lock of `file`.
bool lockedByOther(const std::filesystem::path& file) {
  const int fd = open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool locked = flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  close(fd);
  return locked;
}

std::string hostName() {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return host;
}

}  // namespace

WorkerRecord::WorkerRecord(const SweepLayout& layout, const std::vector<const SweepRun*>& todo) {
  const auto dir = workersDir(layout);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().extension() == ".json" && !lockedByOther(e.path()))
      std::filesystem::remove(e.path(), ec);  // a dead worker's
  }
  nlohmann::json ids = nlohmann::json::array();
  for (const SweepRun* r : todo) ids.push_back(r->id);
  const auto file = dir / (hostName() + "-" + std::to_string(getpid()) + ".json");
  // Locked before it appears under its name: status never sees it unlocked while alive.
  const auto temporary = temporarySibling(file);
  fd_ = open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) return;  // status then relies on the scheduler alone
  flock(fd_, LOCK_EX | LOCK_NB);
  const std::string text =
      nlohmann::json{{"host", hostName()}, {"pid", getpid()}, {"runs", ids}}.dump() + "\n";
  if (write(fd_, text.data(), text.size()) != static_cast<ssize_t>(text.size()) ||
      rename(temporary.c_str(), file.c_str()) != 0) {
    close(fd_);
    fd_ = -1;
    std::filesystem::remove(temporary, ec);
    return;
  }
  file_ = file.string();
}

WorkerRecord::~WorkerRecord() {
  if (fd_ < 0) return;
  std::error_code ec;
  std::filesystem::remove(file_, ec);
  close(fd_);
}

std::set<std::string> runsOfLiveWorkers(const SweepLayout& layout) {
  std::set<std::string> ids;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(workersDir(layout), ec)) {
    if (e.path().extension() != ".json" || !lockedByOther(e.path())) continue;
    std::ifstream in(e.path());
    const auto doc = nlohmann::json::parse(in, nullptr, false);
    if (!doc.is_object() || !doc.contains("runs") || !doc["runs"].is_array()) continue;
    for (const auto& id : doc["runs"]) {
      if (id.is_string()) ids.insert(id.get<std::string>());
    }
  }
  return ids;
}

}  // namespace pfslam::sweep
