#pragma once
// A typed n-dimensional array read from a .npy file or an .npz member: the header plus
// the raw data bytes (nothing else: the npz reader decompresses straight into this
// buffer); converts to double/float in C (row-major) order on request.
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include "io/npy_header.h"

namespace pfslam {

class NpyArray {
 public:
  // Takes the whole .npy content; `where` names it in messages ("Encoders20.npz array
  // 'counts'"). Throws DataError when the header is bad or the data is truncated.
  NpyArray(std::string bytes, std::string where);
  // An array whose header is already parsed: `data` holds at least
  // header.elementCount()·header.itemSize bytes (shared, never written again).
  NpyArray(NpyHeader header, std::shared_ptr<const char[]> data, std::string where);

  const NpyHeader& header() const { return header_; }
  const std::vector<std::size_t>& shape() const { return header_.shape; }
  std::size_t size() const { return header_.elementCount(); }
  NpyType type() const { return header_.type; }
  const std::string& where() const { return where_; }
  // The data bytes in storage order (header().fortranOrder, header().bigEndian).
  const char* data() const { return data_.get(); }
  std::size_t byteSize() const { return size() * header_.itemSize; }

  // All elements converted, in C order (element (i, j) of a 2-D array at i·cols + j,
  // whatever the stored order).
  std::vector<double> toDouble() const;
  std::vector<float> toFloat() const;
  // A scalar (shape () or one element).
  double scalar() const;

  // Throws DataError naming `where` unless the dtype is one of `types`.
  void requireType(std::initializer_list<NpyType> types) const;
  // Throws DataError naming `where` unless the shape matches; a dimension of -1 matches
  // any length. Returns the actual shape.
  const std::vector<std::size_t>& requireShape(std::initializer_list<long> dims) const;

 private:
  template <typename Out>
  std::vector<Out> convert() const;

  NpyHeader header_;
  std::shared_ptr<const char[]> data_;
  std::string where_;
};

// Reads a standalone .npy file. Throws DataError naming the file.
NpyArray readNpyFile(const std::filesystem::path& path);

// Throws DataError "<where>: truncated data: expected N bytes for <dtype> <shape>, found M"
// unless `available` data bytes hold the array of `header`.
void requireNpyData(const NpyHeader& header, std::size_t available, const std::string& where);

}  // namespace pfslam
