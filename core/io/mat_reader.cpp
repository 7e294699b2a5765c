#include "io/mat_reader.h"

#include <matio.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "common/error.h"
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

std::size_t saturatingMul(std::size_t a, std::size_t b) {
  std::size_t r = 0;
  return __builtin_mul_overflow(a, b, &r) ? kNoLimit : r;
}

std::size_t saturatingAdd(std::size_t a, std::size_t b) {
  std::size_t r = 0;
  return __builtin_add_overflow(a, b, &r) ? kNoLimit : r;
}

// libmatio logs read problems to stderr; they surface here as DataErrors instead.
void silenceMatioOnce() {
  static const bool silenced = [] {
    Mat_LogInitFunc("pfslam", [](int, char*) {});
    return true;
  }();
  (void)silenced;
}

// The first bytes of a data element's miMATRIX, from its tag on: up to 4 KiB of an
// uncompressed element (type 14), or of a compressed one's (type 15) inflated stream, as
// far as it inflates. Empty for other elements.
std::string matrixHead(std::FILE* f, long offset, std::uint32_t type, std::uint32_t bytes) {
  if (type != 14 && type != 15) return {};
  std::string raw(type == 14 ? std::min<std::uint64_t>(8 + std::uint64_t{bytes}, 4096)
                             : std::min<std::uint32_t>(bytes, 1024),
                  '\0');
  std::fseek(f, type == 14 ? offset : offset + 8, SEEK_SET);
  raw.resize(std::fread(raw.data(), 1, raw.size(), f));
  if (type == 14) return raw;
  std::string out(4096, '\0');
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return {};
  z.next_in = reinterpret_cast<Bytef*>(raw.data());
  z.avail_in = static_cast<uInt>(raw.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  inflate(&z, Z_SYNC_FLUSH);  // an error mid-stream keeps what was inflated
  out.resize(out.size() - z.avail_out);
  inflateEnd(&z);
  return out;
}

// What a miMATRIX header declares that libmatio's Mat_VarReadInfo allocates before it
// reads anything: the dimensions (rank = the dims sub-element's bytes / 4), the name,
// for structs the field names, and for cell and struct arrays one pointer and one header
// per cell or element × field. Zero where the header is too short to tell. `m` starts
// at the miMATRIX tag.
struct DeclaredHeader {
  std::size_t rank = 0;
  std::size_t entries = 0;
  std::uint64_t largestSubElement = 0;  // bytes: dims, name, field names
};

DeclaredHeader declaredHeader(const std::string& m, bool swap, bool compressed) {
  const auto u32 = [&](std::size_t at) -> std::uint64_t {
    if (at + 4 > m.size()) return 0;
    const auto b = [&](std::size_t k) {
      return std::uint32_t{static_cast<unsigned char>(m[at + k])};
    };
    return swap ? (b(0) << 24) | (b(1) << 16) | (b(2) << 8) | b(3)
                : (b(3) << 24) | (b(2) << 16) | (b(1) << 8) | b(0);
  };
  DeclaredHeader d;
  if (u32(0) != 14) return d;
  // Sub-elements after the array flags (read as 16 bytes whatever their tag says):
  // [type, bytes] tags, or the small format (bytes in the upper half of the type).
  std::size_t at = 24;
  const auto next = [&](std::uint64_t& bytes) -> std::size_t {
    const std::uint64_t tag = u32(at);
    std::size_t data = at + 8;
    if ((tag >> 16) != 0) {
      bytes = tag >> 16;
      data = at + 4;
      at += 8;
    } else {
      bytes = u32(at + 4);
      at += 8 + (bytes + 7) / 8 * 8;
    }
    d.largestSubElement = std::max(d.largestSubElement, bytes);
    return data;
  };
  const std::uint64_t matClass = u32(16) & 0xff;
  std::uint64_t bytes = 0;
  const std::size_t dimsTag = at;
  const std::size_t dims = next(bytes);
  d.rank = bytes / 4;
  // In a compressed element libmatio (1.5, InflateRankDims) sizes its dims buffer from
  // the tag's second word even when the first is a small-format tag, so the larger
  // reading is what it would allocate (a fuzzed tag 0x50000005 0x50000008: 5.3 GB).
  if (compressed) d.rank = std::max<std::size_t>(d.rank, u32(dimsTag + 4) / 4);
  next(bytes);  // name
  if (matClass != MAT_C_CELL && matClass != MAT_C_STRUCT) return d;
  std::size_t entries = 1;
  for (std::uint64_t k = 0; k < d.rank && dims + 4 * k + 4 <= m.size(); ++k)
    entries = saturatingMul(entries, u32(dims + 4 * k));
  if (matClass == MAT_C_CELL) {
    d.entries = entries;
    return d;
  }
  const std::uint64_t nameLength = u32(next(bytes));
  next(bytes);  // field names
  d.entries = nameLength == 0 ? 0 : saturatingMul(entries, bytes / nameLength);
  return d;
}

// Refuses a header that declares more than its element can hold, before libmatio
// allocates it: each dimension takes 4 bytes of the element, each cell or struct field
// entry at least an 8-byte tag (a compressed element may inflate to the unpack limit).
// Fuzzed 3.5 KB files made Mat_VarReadInfo calloc 5.3 GB (a dims sub-element declaring
// 1.3 GB), malloc 3.3 GB for a name declaring 0xc4110802 bytes, or one header per
// element × field of a 1e8-element struct.
void checkDeclaredHeader(std::FILE* f, long offset, std::uint32_t type, std::uint32_t bytes,
                         bool swap, const std::filesystem::path& path) {
  const DeclaredHeader d = declaredHeader(matrixHead(f, offset, type, bytes), swap, type == 15);
  const std::size_t room = type == 15 ? unpackLimit().capFor(bytes) : bytes;
  std::string what;
  if (d.rank > room / 4)
    what = std::to_string(d.rank) + " dimensions";
  else if (d.largestSubElement > room)
    what = "a sub-element (name, dimensions or field names) of " +
           std::to_string(d.largestSubElement) + " bytes";
  else if (d.entries > room / 8)
    what = "a cell or struct array of " + std::to_string(d.entries) + " entries";
  if (what.empty()) return;
  std::fclose(f);
  throw DataError(quotedPath(path) + ": the data element at byte " + std::to_string(offset) +
                  " declares " + what + ", more than its " + std::to_string(bytes) +
                  " bytes can hold");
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
    checkDeclaredHeader(f, offset, type, bytes, swap, path);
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
  for (int r = 0; r < var->rank; ++r) n = saturatingMul(n, var->dims[r]);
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
      std::size_t bytes = saturatingMul(saturatingMul(n, fields), 8);
      if (bytes == kNoLimit || var->data == nullptr) return bytes;
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t f = 0; f < fields; ++f) {
          matvar_t* field = Mat_VarGetStructFieldByIndex(var, f, i);
          if (field != nullptr)
            bytes = saturatingAdd(bytes, declaredMinBytes(field, depth + 1, where));
        }
      }
      return bytes;
    }
    case MAT_C_CELL: {
      std::size_t bytes = saturatingMul(n, 8);
      if (bytes == kNoLimit || var->data == nullptr) return bytes;
      for (std::size_t i = 0; i < n; ++i) {
        matvar_t* cell = Mat_VarGetCell(var, static_cast<int>(i));
        if (cell != nullptr) bytes = saturatingAdd(bytes, declaredMinBytes(cell, depth + 1, where));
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
      return var->isComplex ? saturatingMul(n, 2) : n;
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
