#include "io/npy_array.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>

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

// Index in storage of the element at C-order position k (Fortran arrays are transposed).
class StorageIndex {
 public:
  StorageIndex(const std::vector<std::size_t>& shape, bool fortran)
      : shape_(shape), fortran_(fortran) {}
  std::size_t operator()(std::size_t k) const {
    if (!fortran_ || shape_.size() < 2) return k;
    std::size_t offset = 0, stride = 1;
    // Decompose k (C order: last dimension fastest) and recombine Fortran strides.
    std::vector<std::size_t> idx(shape_.size());
    for (std::size_t d = shape_.size(); d-- > 0;) {
      idx[d] = k % shape_[d];
      k /= shape_[d];
    }
    for (std::size_t d = 0; d < shape_.size(); ++d) {
      offset += idx[d] * stride;
      stride *= shape_[d];
    }
    return offset;
  }

 private:
  const std::vector<std::size_t>& shape_;
  bool fortran_;
};

template <typename T, typename Out>
void convertTyped(const char* data, const NpyHeader& h, std::vector<Out>& out) {
  const std::size_t n = out.size();
  const bool swap = h.bigEndian != (std::endian::native == std::endian::big);
  if (h.fortranOrder && h.shape.size() == 2) {
    const std::size_t rows = h.shape[0], cols = h.shape[1];
    for (std::size_t j = 0; j < cols; ++j) {
      for (std::size_t i = 0; i < rows; ++i) {
        out[i * cols + j] =
            static_cast<Out>(loadElement<T>(data + (j * rows + i) * sizeof(T), swap));
      }
    }
    return;
  }
  const StorageIndex index(h.shape, h.fortranOrder);
  for (std::size_t k = 0; k < n; ++k) {
    out[k] = static_cast<Out>(loadElement<T>(data + index(k) * sizeof(T), swap));
  }
}

std::string shapeOf(std::initializer_list<long> dims) {
  std::string s = "(";
  std::size_t i = 0;
  for (long d : dims) s += (i++ ? ", " : "") + (d < 0 ? std::string("N") : std::to_string(d));
  return s + (dims.size() == 1 ? ",)" : ")");
}

}  // namespace

NpyArray::NpyArray(std::string bytes, std::string where)
    : bytes_(std::move(bytes)), where_(std::move(where)) {
  try {
    header_ = parseNpyHeader(bytes_);
  } catch (const DataError& e) {
    throw DataError(where_ + ": " + e.what());
  }
  const std::size_t need = header_.elementCount() * header_.itemSize;
  if (bytes_.size() - header_.dataOffset < need) {
    throw DataError(where_ + ": truncated data: expected " + std::to_string(need) + " bytes for " +
                    npyTypeName(header_.type) + " " + header_.shapeString() + ", found " +
                    std::to_string(bytes_.size() - header_.dataOffset));
  }
}

template <typename Out>
std::vector<Out> NpyArray::convert() const {
  std::vector<Out> out(size());
  const char* data = bytes_.data() + header_.dataOffset;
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
