#include "io/mat_reader.h"

#include <matio.h>

#include <cstdint>
#include <cstdio>

#include "common/error.h"
#include "io/quoted_path.h"

namespace pfslam {
namespace {

template <typename T>
void copyAs(const void* data, std::vector<double>& out) {
  const T* p = static_cast<const T*>(data);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = static_cast<double>(p[k]);
}

// libmatio logs read problems to stderr; they surface here as DataErrors instead.
void silenceMatioOnce() {
  static const bool silenced = [] {
    Mat_LogInitFunc("pfslam", [](int, char*) {});
    return true;
  }();
  (void)silenced;
}

// MAT v5 layout: a 128-byte header (endian indicator "IM" at byte 126 on little-endian
// files), then data elements, each an 8-byte tag [type u32, byte count u32] and its
// bytes (padded to 8 unless compressed, type 15). libmatio does not notice a file cut
// inside the last compressed element, so the element chain is checked here.
void checkV5Elements(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return;
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  unsigned char head[128];
  std::fseek(f, 0, SEEK_SET);
  const bool haveHeader = std::fread(head, 1, 128, f) == 128;
  const bool swap = haveHeader && head[126] == 'M' && head[127] == 'I';
  long offset = 128;
  while (haveHeader && offset + 8 <= size) {
    unsigned char tag[8];
    std::fseek(f, offset, SEEK_SET);
    if (std::fread(tag, 1, 8, f) != 8) break;
    const auto u32 = [&](int at) {
      return swap ? (std::uint32_t{tag[at]} << 24) | (std::uint32_t{tag[at + 1]} << 16) |
                        (std::uint32_t{tag[at + 2]} << 8) | tag[at + 3]
                  : (std::uint32_t{tag[at + 3]} << 24) | (std::uint32_t{tag[at + 2]} << 16) |
                        (std::uint32_t{tag[at + 1]} << 8) | tag[at];
    };
    const std::uint32_t type = u32(0), bytes = u32(4);
    const long padded = type == 15 ? bytes : (bytes + 7) / 8 * 8;
    if (offset + 8 + static_cast<long>(bytes) > size) {
      std::fclose(f);
      throw DataError(quotedPath(path) + ": truncated: the data element at byte " +
                      std::to_string(offset) + " declares " + std::to_string(bytes) +
                      " bytes but the file ends at byte " + std::to_string(size));
    }
    offset += 8 + padded;
  }
  std::fclose(f);
}

}  // namespace

MatMatrix matrixOf(const matvar_t* var, const std::string& where) {
  if (var == nullptr) throw DataError(where + ": missing");
  if (var->isComplex) throw DataError(where + ": expected a real numeric array, got complex");
  if (var->rank != 2) {
    throw DataError(where + ": expected a 2-D array, got rank " + std::to_string(var->rank));
  }
  MatMatrix m;
  m.rows = var->dims[0];
  m.cols = var->dims[1];
  m.values.resize(m.rows * m.cols);
  if (!m.values.empty() && var->data == nullptr) throw DataError(where + ": no data (truncated?)");
  switch (var->class_type) {
    case MAT_C_DOUBLE:
      copyAs<double>(var->data, m.values);
      break;
    case MAT_C_SINGLE:
      copyAs<float>(var->data, m.values);
      break;
    case MAT_C_INT8:
      copyAs<std::int8_t>(var->data, m.values);
      break;
    case MAT_C_UINT8:
      copyAs<std::uint8_t>(var->data, m.values);
      break;
    case MAT_C_INT16:
      copyAs<std::int16_t>(var->data, m.values);
      break;
    case MAT_C_UINT16:
      copyAs<std::uint16_t>(var->data, m.values);
      break;
    case MAT_C_INT32:
      copyAs<std::int32_t>(var->data, m.values);
      break;
    case MAT_C_UINT32:
      copyAs<std::uint32_t>(var->data, m.values);
      break;
    case MAT_C_INT64:
      copyAs<std::int64_t>(var->data, m.values);
      break;
    case MAT_C_UINT64:
      copyAs<std::uint64_t>(var->data, m.values);
      break;
    default:
      throw DataError(where + ": expected a numeric array, got MATLAB class " +
                      std::to_string(static_cast<int>(var->class_type)));
  }
  return m;
}

MatFile::MatFile(const std::filesystem::path& path) : path_(path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw DataError("cannot open " + quotedPath(path) + ": no such file");
  }
  silenceMatioOnce();
  mat_ = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  if (mat_ == nullptr) throw DataError(quotedPath(path) + ": not a readable MATLAB .mat file");
  if (Mat_GetVersion(mat_) == MAT_FT_MAT5) {
    try {
      checkV5Elements(path);
    } catch (...) {
      Mat_Close(mat_);
      throw;
    }
  }
}

MatFile::~MatFile() {
  if (mat_ != nullptr) Mat_Close(mat_);
}

std::string MatFile::where(const std::string& name) const {
  return quotedPath(path_) + " variable '" + name + "'";
}

bool MatFile::contains(const std::string& name) const {
  matvar_t* info = Mat_VarReadInfo(mat_, name.c_str());
  if (info == nullptr) return false;
  Mat_VarFree(info);
  return true;
}

std::shared_ptr<matvar_t> MatFile::read(const std::string& name) const {
  matvar_t* var = Mat_VarRead(mat_, name.c_str());
  if (var == nullptr) {
    throw DataError(where(name) + ": absent or unreadable (truncated or corrupt file?)");
  }
  return std::shared_ptr<matvar_t>(var, Mat_VarFree);
}

}  // namespace pfslam
