#pragma once
// Helpers for fuzz targets whose parser reads files or folders (libmatio, libzip, the
// loaders): the input is written to a per-process scratch folder in /dev/shm (tmpfs,
// so a million executions do not touch the disk).
//  * writeInput(name, bytes): one file;
//  * writeFolder(bytes): a folder from an archive of files in the text form
//      "@@@ relative/path\n<content up to the next @@@ line>" (scripts/fuzz-corpus
//    writes seeds in it), so the fuzzer mutates names and contents of several files.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "io/unpack_limit.h"

namespace pfslam::fuzz {

inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm")
                                           ? "/dev/shm"
                                           : std::filesystem::temp_directory_path();
    auto d = base / ("pfslam-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    // Keep decompression within libFuzzer's -rss_limit_mb (2 GB by default) and fast: a
    // small bomb stops at 1 MiB (the cap's logic is the same at any floor), not 64 MiB.
    UnpackLimit limit;
    limit.floorBytes = std::size_t{1} << 20;
    setUnpackLimit(limit);
    return d;
  }();
  return dir;
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

inline std::filesystem::path writeInput(const std::string& name, std::string_view bytes) {
  const auto p = scratch() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p;
}

inline std::filesystem::path writeFolder(std::string_view archive) {
  namespace fs = std::filesystem;
  const fs::path root = scratch() / "folder";
  std::error_code ec;
  fs::remove_all(root, ec);
  fs::create_directories(root);
  std::size_t pos = archive.find("@@@ ");
  while (pos != std::string_view::npos) {
    const std::size_t eol = archive.find('\n', pos);
    if (eol == std::string_view::npos) break;
    const std::string name(archive.substr(pos + 4, eol - pos - 4));
    const std::size_t next = archive.find("\n@@@ ", eol);
    const std::size_t end = next == std::string_view::npos ? archive.size() : next;
    const fs::path rel = fs::path(name).lexically_normal();
    // Names stay inside the folder: no absolute paths, no "..".
    if (!name.empty() && rel.is_relative() && !rel.empty() && *rel.begin() != "..") {
      fs::create_directories((root / rel).parent_path(), ec);
      std::ofstream(root / rel, std::ios::binary)
          .write(archive.data() + eol + 1, static_cast<std::streamsize>(end - eol - 1));
    }
    pos = next == std::string_view::npos ? next : next + 1;
  }
  return root;
}

}  // namespace pfslam::fuzz
