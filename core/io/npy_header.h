#pragma once
// Parser of the NumPy .npy header (format versions 1.0, 2.0, 3.0):
//   "\x93NUMPY" major minor, header length (u16 for v1, u32 for v2/3), then a Python
//   dict literal {'descr': '<f8', 'fortran_order': False, 'shape': (4, 4956), }.
// Supported dtypes: f8 f4 i2 i4 i8 u2 u1 b1, little ('<', '|', '=') or big ('>') endian.
// Pure function of the bytes (fuzzed in fuzz/fuzz_npy.cpp).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace pfslam {

enum class NpyType { Float64, Float32, Int16, Int32, Int64, UInt16, UInt8, Bool };

struct NpyHeader {
  NpyType type = NpyType::Float64;
  std::string descr;         // as written, e.g. "<f8"
  std::size_t itemSize = 8;  // bytes per element
  bool bigEndian = false;
  bool fortranOrder = false;
  std::vector<std::size_t> shape;  // () for a scalar
  std::size_t dataOffset = 0;      // first data byte after the header
  std::size_t elementCount() const;
  std::string shapeString() const;  // "(4, 4956)", "(1081,)", "()"
};

// Parses the header at the start of `bytes`. Throws DataError "<what was expected>"
// (the caller prefixes the file and array name) on a bad magic, an unsupported version
// or dtype, a malformed dict, or a shape whose byte size overflows.
NpyHeader parseNpyHeader(std::string_view bytes);

// Name of the dtype for messages, e.g. "int16".
std::string npyTypeName(NpyType type);

}  // namespace pfslam
