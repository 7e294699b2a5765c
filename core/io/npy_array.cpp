#include "io/npy_array.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "common/error.h"
#include "io/compressed_file.h"
#include "io/quoted_path.h"

namespace pfslam {
namespace {

template <typename T>
T loadElement(const char* p, bool swap) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  if (swap && sizeof(T) > 1) {
    char* c = reinterpret_cast<char*>(&v);
    std::reverse(c, c + sizeof(T));
  }
  return v;
}

// Contiguous elements data[0..n) → out[0..n): a copy when the types agree, else one
// tight (vectorisable) conversion loop.
template <typename T, typename Out>
void convertRun(const char* data, Out* out, std::size_t n, bool swap) {
  if constexpr (std::is_same_v<T, Out>) {
    if (!swap) {
      if (n > 0) std::memcpy(out, data, n * sizeof(T));
      return;
    }
  }
  if (!swap) {
    for (std::size_t k = 0; k < n; ++k) {
      T v;
      std::memcpy(&v, data + k * sizeof(T), sizeof(T));
      out[k] = static_cast<Out>(v);
    }
    return;
  }
  for (std::size_t k = 0; k < n; ++k)
    out[k] = static_cast<Out>(loadElement<T>(data + k * sizeof(T), true));
}

// A Fortran-order (rows, cols) matrix (element (i, j) at j·rows + i) into C order,
// transposed in tiles so that reads and writes both stay within a few cache lines.
template <typename T, typename Out>
void transpose2d(const char* data, Out* out, std::size_t rows, std::size_t cols, bool swap) {
  constexpr std::size_t kTile = 32;
  for (std::size_t j0 = 0; j0 < cols; j0 += kTile) {
    const std::size_t j1 = std::min(cols, j0 + kTile);
    for (std::size_t i0 = 0; i0 < rows; i0 += kTile) {
      const std::size_t i1 = std::min(rows, i0 + kTile);
      for (std::size_t j = j0; j < j1; ++j) {
        const char* column = data + j * rows * sizeof(T);
        for (std::size_t i = i0; i < i1; ++i) {
          out[i * cols + j] = static_cast<Out>(loadElement<T>(column + i * sizeof(T), swap));
        }
      }
    }
  }
}

// Any Fortran-order array of 3 or more dimensions: walks the C-order positions with an
// odometer over the index, keeping the storage offset up to date.
template <typename T, typename Out>
void fortranToC(const char* data, Out* out, const std::vector<std::size_t>& shape, bool swap) {
  const std::size_t dims = shape.size();
  std::vector<std::size_t> stride(dims), idx(dims, 0);
  std::size_t s = 1;
  for (std::size_t d = 0; d < dims; ++d) {
    stride[d] = s;
    s *= shape[d];
  }
  const std::size_t n = s;
  std::size_t offset = 0;
  for (std::size_t k = 0; k < n; ++k) {
    out[k] = static_cast<Out>(loadElement<T>(data + offset * sizeof(T), swap));
    for (std::size_t d = dims; d-- > 0;) {
      if (++idx[d] < shape[d]) {
        offset += stride[d];
        break;
      }
      offset -= (shape[d] - 1) * stride[d];
      idx[d] = 0;
    }
  }
}

template <typename T, typename Out>
void convertTyped(const char* data, const NpyHeader& h, std::vector<Out>& out) {
  const bool swap = sizeof(T) > 1 && h.bigEndian != (std::endian::native == std::endian::big);
  std::size_t nonUnit = 0;
  for (std::size_t d : h.shape) nonUnit += d > 1 ? 1 : 0;
  if (!h.fortranOrder || nonUnit < 2) {
    // C order, or at most one dimension longer than 1: storage order is C order.
    convertRun<T>(data, out.data(), out.size(), swap);
  } else if (h.shape.size() == 2) {
    transpose2d<T>(data, out.data(), h.shape[0], h.shape[1], swap);
  } else {
    fortranToC<T>(data, out.data(), h.shape, swap);
  }
}

std::string shapeOf(std::initializer_list<long> dims) {
  std::string s = "(";
  std::size_t i = 0;
  for (long d : dims) s += (i++ ? ", " : "") + (d < 0 ? std::string("N") : std::to_string(d));
  return s + (dims.size() == 1 ? ",)" : ")");
}

}  // namespace

void requireNpyData(const NpyHeader& header, std::size_t available, const std::string& where) {
  const std::size_t need = header.elementCount() * header.itemSize;
  if (available < need) {
    throw DataError(where + ": truncated data: expected " + std::to_string(need) + " bytes for " +
                    npyTypeName(header.type) + " " + header.shapeString() + ", found " +
                    std::to_string(available));
  }
}

NpyArray::NpyArray(std::string bytes, std::string where) : where_(std::move(where)) {
  try {
    header_ = parseNpyHeader(bytes);
  } catch (const DataError& e) {
    throw DataError(where_ + ": " + e.what());
  }
  requireNpyData(header_, bytes.size() - header_.dataOffset, where_);
  // The data stays in the string: an aliasing pointer keeps it alive.
  const auto owner = std::make_shared<const std::string>(std::move(bytes));
  data_ = std::shared_ptr<const char[]>(owner, owner->data() + header_.dataOffset);
}

NpyArray::NpyArray(NpyHeader header, std::shared_ptr<const char[]> data, std::string where)
    : header_(std::move(header)), data_(std::move(data)), where_(std::move(where)) {}

template <typename Out>
std::vector<Out> NpyArray::convert() const {
  std::vector<Out> out(size());
  const char* data = data_.get();
  switch (header_.type) {
    case NpyType::Float64:
      convertTyped<double>(data, header_, out);
      break;
    case NpyType::Float32:
      convertTyped<float>(data, header_, out);
      break;
    case NpyType::Int16:
      convertTyped<std::int16_t>(data, header_, out);
      break;
    case NpyType::Int32:
      convertTyped<std::int32_t>(data, header_, out);
      break;
    case NpyType::Int64:
      convertTyped<std::int64_t>(data, header_, out);
      break;
    case NpyType::UInt16:
      convertTyped<std::uint16_t>(data, header_, out);
      break;
    case NpyType::UInt8:
      convertTyped<std::uint8_t>(data, header_, out);
      break;
    case NpyType::Bool:
      convertTyped<std::uint8_t>(data, header_, out);
      break;
  }
  return out;
}

std::vector<double> NpyArray::toDouble() const {
  return convert<double>();
}
std::vector<float> NpyArray::toFloat() const {
  return convert<float>();
}

double NpyArray::scalar() const {
  if (size() != 1) {
    throw DataError(where_ + ": expected a scalar, got shape " + header_.shapeString());
  }
  return toDouble().front();
}

void NpyArray::requireType(std::initializer_list<NpyType> types) const {
  if (std::find(types.begin(), types.end(), header_.type) != types.end()) return;
  std::string names;
  for (NpyType t : types) names += (names.empty() ? "" : " or ") + npyTypeName(t);
  throw DataError(where_ + ": expected dtype " + names + ", got " + npyTypeName(header_.type) +
                  " ('" + header_.descr + "')");
}

const std::vector<std::size_t>& NpyArray::requireShape(std::initializer_list<long> dims) const {
  bool ok = dims.size() == header_.shape.size();
  std::size_t i = 0;
  for (long d : dims) {
    if (ok && d >= 0 && header_.shape[i] != static_cast<std::size_t>(d)) ok = false;
    ++i;
  }
  if (!ok) {
    throw DataError(where_ + ": expected shape " + shapeOf(dims) + ", got " +
                    header_.shapeString());
  }
  return header_.shape;
}

NpyArray readNpyFile(const std::filesystem::path& path) {
  return NpyArray(readDecompressed(path), quotedPath(path));
}

}  // namespace pfslam
