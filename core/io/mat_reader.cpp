#include "io/mat_reader.h"

#include <matio.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "common/error.h"
#include "common/saturating_math.h"
#include "io/mat_element_check.h"
#include "io/quoted_path.h"
#include "io/unpack_limit.h"

namespace pfslam {
namespace {

template <typename T>
void copyAs(const void* data, std::vector<double>& out) {
  const T* p = static_cast<const T*>(data);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = static_cast<double>(p[k]);
}

constexpr std::size_t kNoLimit = std::numeric_limits<std::size_t>::max();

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
    if (const auto what = checkMatElement(f, offset, type, bytes, swap)) {
      std::fclose(f);
      throw DataError(quotedPath(path) + ": the data element at byte " + std::to_string(offset) +
                      " " + *what);
    }
    offset += 8 + padded;
  }
  std::fclose(f);
}

// MAT v5 and v7.3 files open with a 128-byte header whose bytes 126-127 are the endian
// indicator "IM" (or "MI"). Anything else is refused before libmatio sees it: its
// fallback for header-less files, MAT v4, sizes buffers from the first bytes as a v4
// matrix header and fills them (a fuzzed 1.3 KB file: 1.4 GB and 34 s in Mat_Open).
bool hasV5Header(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  unsigned char head[128];
  const bool whole = std::fread(head, 1, 128, f) == 128;
  std::fclose(f);
  return whole &&
         ((head[126] == 'I' && head[127] == 'M') || (head[126] == 'M' && head[127] == 'I'));
}

std::size_t elementCount(const matvar_t* var) {
  std::size_t n = 1;
  for (int r = 0; r < var->rank; ++r) n = saturatingMul<std::size_t>(n, var->dims[r]);
  return n;
}

std::string dimsText(const matvar_t* var) {
  std::string s;
  for (int r = 0; r < var->rank; ++r) s += (r > 0 ? " x " : "") + std::to_string(var->dims[r]);
  return s;
}

// The fewest bytes a file needs to hold what a variable's header declares (its
// dimensions, as Mat_VarReadInfo reads them, before any data is allocated): one byte per
// numeric, char or logical element (MATLAB may store doubles as miUINT8), one 8-byte tag
// per struct field or cell element, and their own contents, recursively. libmatio
// allocates elements × class size before it reads, so a bound on this bounds its
// allocation to 8x. Saturates at SIZE_MAX; nesting deeper than 32 is refused.
// (Sparse, function and object classes are sized by libmatio from their sub-elements.)
std::size_t declaredMinBytes(matvar_t* var, int depth, const std::string& where) {
  if (depth > 32) throw DataError(where + ": structs or cells nested more than 32 deep");
  const std::size_t n = elementCount(var);
  switch (var->class_type) {
    case MAT_C_STRUCT: {
      const std::size_t fields = Mat_VarGetNumberOfFields(var);
      std::size_t bytes = saturatingMul<std::size_t>(saturatingMul<std::size_t>(n, fields), 8);
      if (bytes == kNoLimit || var->data == nullptr) return bytes;
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t f = 0; f < fields; ++f) {
          matvar_t* field = Mat_VarGetStructFieldByIndex(var, f, i);
          if (field != nullptr)
            bytes = saturatingAdd<std::size_t>(bytes, declaredMinBytes(field, depth + 1, where));
        }
      }
      return bytes;
    }
    case MAT_C_CELL: {
      std::size_t bytes = saturatingMul<std::size_t>(n, 8);
      if (bytes == kNoLimit || var->data == nullptr) return bytes;
      for (std::size_t i = 0; i < n; ++i) {
        matvar_t* cell = Mat_VarGetCell(var, static_cast<int>(i));
        if (cell != nullptr)
          bytes = saturatingAdd<std::size_t>(bytes, declaredMinBytes(cell, depth + 1, where));
      }
      return bytes;
    }
    case MAT_C_EMPTY:   // an empty field or cell: a bare tag
    case MAT_C_SPARSE:  // libmatio sizes these from their sub-elements' byte counts
    case MAT_C_FUNCTION:
    case MAT_C_OBJECT:
    case MAT_C_OPAQUE:
      return 0;
    default:
      return var->isComplex ? saturatingMul<std::size_t>(n, 2) : n;
  }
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
  // Checked before anything is allocated: libmatio leaves data null when its own
  // allocation of the declared size failed (a fuzzed 1.5 KB file declared 79 TB; the
  // resize below then threw std::bad_alloc), and holds nbytes bytes when it succeeded.
  const std::size_t n = saturatingMul<std::size_t>(m.rows, m.cols);
  if (n > 0 && var->data == nullptr) throw DataError(where + ": no data (truncated?)");
  if (n > 0 && (var->data_size == 0 || var->nbytes / var->data_size < n)) {
    throw DataError(where + ": declares " + std::to_string(m.rows) + " x " +
                    std::to_string(m.cols) + " elements but holds " + std::to_string(var->nbytes) +
                    " bytes");
  }
  m.values.resize(n);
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
  if (!hasV5Header(path)) {
    throw DataError(quotedPath(path) +
                    ": not a MATLAB v5/v7.3 .mat file (no 128-byte header with the endian "
                    "indicator 'IM' at byte 126; MAT v4 files are not read)");
  }
  mat_ = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  if (mat_ == nullptr) throw DataError(quotedPath(path) + ": not a readable MATLAB .mat file");
  fileBytes_ = static_cast<std::size_t>(std::filesystem::file_size(path, ec));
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

void MatFile::checkDeclaredSize(const std::string& name) const {
  matvar_t* info = Mat_VarReadInfo(mat_, name.c_str());
  if (info == nullptr) return;  // Mat_VarRead below reports it
  const std::unique_ptr<matvar_t, void (*)(matvar_t*)> owned(info, Mat_VarFree);
  const std::size_t need = declaredMinBytes(info, 0, where(name));
  // An uncompressed v5 variable lies inside the file; a compressed one (v5 miCOMPRESSED,
  // v7.3 HDF5) may unpack to at most the unpack limit (io/unpack_limit.h).
  const bool plain =
      Mat_GetVersion(mat_) == MAT_FT_MAT5 && info->compression == MAT_COMPRESSION_NONE;
  const UnpackLimit limit = unpackLimit();
  const std::size_t room = plain ? fileBytes_ : limit.capFor(fileBytes_);
  if (need <= room) return;
  const std::string declared =
      where(name) + ": declares dimensions " + dimsText(info) + " (at least " +
      (need == kNoLimit ? std::string("2^64") : std::to_string(need)) + " bytes)";
  if (plain) {
    throw DataError(declared + " but the file holds " + std::to_string(fileBytes_) +
                    " bytes (corrupt or truncated header?)");
  }
  throw DataError(declared + ", which " + limit.describe(fileBytes_));
}

std::shared_ptr<matvar_t> MatFile::read(const std::string& name) const {
  checkDeclaredSize(name);  // before libmatio allocates what the header declares
  matvar_t* var = Mat_VarRead(mat_, name.c_str());
  if (var == nullptr) {
    throw DataError(where(name) + ": absent or unreadable (truncated or corrupt file?)");
  }
  return std::shared_ptr<matvar_t>(var, Mat_VarFree);
}

}  // namespace pfslam
