#pragma once
// NpzWriter: writes NumPy .npz archives (a zip of .npy members, like numpy.savez but
// deflate-compressed) with libzip. The .npy header (format version 1.0, NumPy's
// "format" module / NEP 1) is written by hand because no Debian package writes .npy
// from C++: magic "\x93NUMPY", version bytes 1 0, a little-endian u16 header length,
// then the dict "{'descr': '<f8', 'fortran_order': False, 'shape': (4, 4956), }" padded
// with spaces and ended by '\n' so that the data starts at a multiple of 64 bytes.
// Data is written in the host's (little-endian) byte order, in the order given.
// Members carry a fixed time stamp, so equal content gives byte-identical files.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace pfslam {

// The .npy header for an array of `descr` ("<f8", "<f4", "<i2"), order and shape
// (empty shape = scalar).
std::string npyHeader(const std::string& descr, bool fortranOrder,
                      const std::vector<std::size_t>& shape);

class NpzWriter {
 public:
  // Values in memory order: C order (last index fastest) unless fortranOrder (first
  // index fastest). Throws Error when the count does not match the shape.
  void addFloat64(const std::string& name, const std::vector<double>& values,
                  const std::vector<std::size_t>& shape, bool fortranOrder = false);
  void addFloat32(const std::string& name, const std::vector<float>& values,
                  const std::vector<std::size_t>& shape, bool fortranOrder = false);
  void addInt16(const std::string& name, const std::vector<std::int16_t>& values,
                const std::vector<std::size_t>& shape, bool fortranOrder = false);
  // A 0-d float64 array (numpy scalar), e.g. angle_min.
  void addScalar(const std::string& name, double value);

  // Writes the archive atomically (temporary sibling, then rename). Throws Error
  // naming the file when it cannot be written.
  void write(const std::filesystem::path& file) const;

 private:
  template <typename T>
  void add(const std::string& name, const char* descr, const std::vector<T>& values,
           const std::vector<std::size_t>& shape, bool fortranOrder);

  struct Member {
    std::string name;  // without ".npy"
    std::string bytes;
  };
  std::vector<Member> members_;
};

}  // namespace pfslam
