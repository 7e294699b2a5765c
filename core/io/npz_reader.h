#pragma once
// Reader of NumPy .npz archives (a zip of .npy members, stored or deflated) on libzip.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/npy_array.h"

namespace pfslam {

class NpzReader {
 public:
  // Opens the archive. Throws DataError naming the file when it is missing or not a
  // readable zip archive.
  explicit NpzReader(const std::filesystem::path& path);
  ~NpzReader();
  NpzReader(const NpzReader&) = delete;
  NpzReader& operator=(const NpzReader&) = delete;

  // Array names without the ".npy" suffix, in archive order.
  std::vector<std::string> names() const;
  bool contains(const std::string& name) const;
  // Reads and decompresses array `name` (CRC checked). Throws DataError naming the
  // file and the array when it is absent, truncated or corrupt.
  NpyArray read(const std::string& name) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  struct Archive;
  std::filesystem::path path_;
  std::unique_ptr<Archive> archive_;
};

}  // namespace pfslam
