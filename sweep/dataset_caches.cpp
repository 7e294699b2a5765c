#include "sweep/dataset_caches.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <map>

#include "common/error.h"
#include "datasets/open_dataset.h"
#include "io/dataset_cache.h"
#include "sweep/run_process.h"

namespace pfslam::sweep {
namespace {

// An exclusive flock held for the object's lifetime. Where the file system has no locks
// (some network file systems), it holds none: the atomic rename still keeps the cache
// whole, two processes may then both build it.
class FileLock {
 public:
  explicit FileLock(const std::filesystem::path& file)
      : fd_(open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ < 0) return;
    while (flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
  }
  ~FileLock() {
    if (fd_ >= 0) close(fd_);  // releases the lock
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

void buildCache(const std::string& source, const std::filesystem::path& file) {
  const auto build = [&] {
    writeDatasetCache(openDataset(source), file);
    return 0;
  };
  if (!singleThreaded()) {  // a fork would lose the other threads: build here
    build();
    return;
  }
  const pid_t pid = forkProcess({}, build);  // the simulator's TBB threads stay in the child
  if (waitChild(pid) != 0 || !std::filesystem::exists(file))
    throw Error("sweep: building the dataset cache of " + source + " (" + file.string() +
                ") failed");
}

}  // namespace

bool isSimulatedSource(const std::string& source) {
  return source == "demo" || source.starts_with("demo:") || source.starts_with("sim:");
}

std::filesystem::path datasetCachePath(const SweepLayout& layout, const std::string& source) {
  std::string name = source;
  for (char& c : name) {
    if (c == ':' || c == '/') c = '-';
  }
  return layout.root / "datasets" / (name + kDatasetCacheExtension);
}

std::vector<SweepRun> withDatasetCaches(const std::vector<SweepRun>& runs,
                                        const SweepLayout& layout) {
  std::map<std::string, std::filesystem::path> caches;
  for (const auto& r : runs) {
    if (!isSimulatedSource(r.source) || caches.contains(r.source)) continue;
    const auto file = datasetCachePath(layout, r.source);
    std::filesystem::create_directories(file.parent_path());
    {
      FileLock lock(std::filesystem::path(file).replace_extension(".lock"));
      if (!isCurrentDatasetCache(file)) buildCache(r.source, file);
    }
    caches[r.source] = file;
  }
  std::vector<SweepRun> out = runs;
  for (auto& r : out) {
    if (const auto it = caches.find(r.source); it != caches.end()) r.source = it->second.string();
  }
  return out;
}

}  // namespace pfslam::sweep
