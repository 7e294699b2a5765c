#pragma once
// Test helper: writes .npy bytes and .npz archives (libzip) in NumPy's format, so the
// tests can build the absent files of data/README.md with exact, known values.
#include <zip.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace pfslam::test {

// One .npy file: header dict padded to a multiple of 64 bytes, then raw bytes.
inline std::string npyBytes(const std::string& descr, const std::vector<std::size_t>& shape,
                            const std::string& data, bool fortran = false) {
  std::string shp = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) shp += (i ? ", " : "") + std::to_string(shape[i]);
  shp += shape.size() == 1 ? ",)" : ")";
  std::string dict = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") +
                     ", 'shape': " + shp + ", }";
  while ((10 + dict.size() + 1) % 64 != 0) dict += ' ';
  dict += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  out += static_cast<char>(dict.size() & 0xff);
  out += static_cast<char>(dict.size() >> 8);
  return out + dict + data;
}

template <typename T>
std::string rawBytes(const std::vector<T>& v) {
  std::string s(v.size() * sizeof(T), '\0');
  if (!v.empty()) std::memcpy(s.data(), v.data(), s.size());
  return s;
}

template <typename T>
std::string npy(const std::string& descr, const std::vector<std::size_t>& shape,
                const std::vector<T>& values, bool fortran = false) {
  return npyBytes(descr, shape, rawBytes(values), fortran);
}

inline std::string npyScalar(double v) {
  return npy<double>("<f8", {}, {v});
}

// Writes `members` (name → .npy bytes) as an .npz; deflated unless `store`.
inline void writeNpz(const std::filesystem::path& path,
                     const std::map<std::string, std::string>& members, bool store = false) {
  std::filesystem::create_directories(path.parent_path());
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  if (z == nullptr) throw std::runtime_error("zip_open failed");
  for (const auto& [name, bytes] : members) {
    zip_source_t* src = zip_source_buffer(z, bytes.data(), bytes.size(), 0);
    const zip_int64_t idx = zip_file_add(z, (name + ".npy").c_str(), src, ZIP_FL_OVERWRITE);
    zip_set_file_compression(z, static_cast<zip_uint64_t>(idx),
                             store ? ZIP_CM_STORE : ZIP_CM_DEFLATE, 0);
  }
  if (zip_close(z) != 0) throw std::runtime_error("zip_close failed");
}

}  // namespace pfslam::test
