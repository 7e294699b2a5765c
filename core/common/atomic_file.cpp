#include "common/atomic_file.h"

#include <atomic>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>

#include "common/error.h"

namespace pfslam {

std::filesystem::path temporarySibling(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  std::string name = "." + target.filename().string() + ".tmp." + std::to_string(::getpid()) +
                     "." + std::to_string(counter.fetch_add(1));
  // Keep the extension last so that writers that pick a format by extension still work.
  name += target.extension().string();
  return target.parent_path() / name;
}

void commitTemporary(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw Error("cannot move the written file into place at '" + target.string() + "'");
  }
}

void writeFileAtomically(const std::filesystem::path& target,
                         const std::function<void(std::ostream&)>& write) {
  std::error_code ec;
  if (!target.parent_path().empty()) std::filesystem::create_directories(target.parent_path(), ec);
  const std::filesystem::path tmp = temporarySibling(target);
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("cannot open '" + tmp.string() + "' for writing");
    write(out);
    out.flush();
    if (!out) throw Error("write failed for '" + target.string() + "'");
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
  commitTemporary(tmp, target);
}

void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes) {
  writeFileAtomically(target, [&](std::ostream& out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
}

}  // namespace pfslam
