#include "io/mat_element_check.h"

#include <matio.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstring>

#include "common/saturating_math.h"
#include "io/unpack_limit.h"

namespace pfslam {
namespace {

constexpr int kMaxDepth = 32;  // libmatio recurses once per level; real files nest a few
// The element's bytes from its miMATRIX tag on: read from the file (miMATRIX) or
// inflated from it (miCOMPRESSED), through a 64 KiB buffer; position() counts them.
class ElementStream {
 public:
  ElementStream(std::FILE* f, long offset, std::uint32_t type, std::uint32_t bytes)
      : f_(f), compressed_(type == 15) {
    std::fseek(f, compressed_ ? offset + 8 : offset, SEEK_SET);
    left_ = compressed_ ? bytes : std::uint64_t{bytes} + 8;
    zlibReady_ = compressed_ && inflateInit(&z_) == Z_OK;
  }
  ~ElementStream() {
    if (zlibReady_) inflateEnd(&z_);
  }
  ElementStream(const ElementStream&) = delete;
  ElementStream& operator=(const ElementStream&) = delete;

  // The next n bytes into `out` (nullptr: skipped); false where the stream ends first.
  bool take(unsigned char* out, std::uint64_t n) {
    while (n > 0) {
      if (next_ == end_ && !refill()) return false;
      const std::size_t k = static_cast<std::size_t>(std::min<std::uint64_t>(n, end_ - next_));
      if (out != nullptr) std::memcpy(out, next_, k), out += k;
      next_ += k;
      position_ += k;
      n -= k;
    }
    return true;
  }
  std::uint64_t position() const { return position_; }

 private:
  bool refill() {
    next_ = end_ = buffer_.data();
    if (!compressed_) {
      const auto want = static_cast<std::size_t>(std::min<std::uint64_t>(buffer_.size(), left_));
      const std::size_t got = std::fread(buffer_.data(), 1, want, f_);
      left_ -= got;
      end_ += got;
      return got > 0;
    }
    if (!zlibReady_) return false;
    for (;;) {
      if (z_.avail_in == 0 && left_ > 0) {
        const auto want = static_cast<std::size_t>(std::min<std::uint64_t>(input_.size(), left_));
        const std::size_t got = std::fread(input_.data(), 1, want, f_);
        left_ = got == want ? left_ - got : 0;
        z_.next_in = input_.data();
        z_.avail_in = static_cast<uInt>(got);
      }
      z_.next_out = buffer_.data();
      z_.avail_out = static_cast<uInt>(buffer_.size());
      const int rc = inflate(&z_, Z_NO_FLUSH);
      end_ = buffer_.data() + (buffer_.size() - z_.avail_out);
      if (end_ != next_) return true;
      if (rc != Z_OK || (z_.avail_in == 0 && left_ == 0)) return false;
    }
  }

  std::FILE* f_;
  bool compressed_;
  bool zlibReady_ = false;
  std::uint64_t left_ = 0;  // bytes of the element still in the file
  z_stream z_{};
  std::array<unsigned char, 16384> input_{};
  std::array<unsigned char, 65536> buffer_{};
  unsigned char* next_ = buffer_.data();
  unsigned char* end_ = buffer_.data();
  std::uint64_t position_ = 0;
};

// A sub-element's tag: its type and byte count, and in the small format (byte count in
// the upper half of the first word) its up to 4 data bytes, already read.
struct Tag {
  std::uint32_t type = 0;
  std::uint64_t bytes = 0;
  std::uint32_t second = 0;  // the tag's second word: the byte count, or small data
  bool small = false;
};

class Walker {
 public:
  Walker(ElementStream& s, bool swap, bool compressed)
      : s_(s), swap_(swap), compressed_(compressed) {}

  // The array whose tag is next, inside `room` bytes; sets ended_ where the stream ends.
  std::optional<std::string> array(std::uint64_t room, int depth);
  bool ended() const { return ended_; }

 private:
  std::uint32_t word(const unsigned char* b) const {
    const auto u = [&](int k) { return std::uint32_t{b[k]}; };
    return swap_ ? (u(0) << 24) | (u(1) << 16) | (u(2) << 8) | u(3)
                 : (u(3) << 24) | (u(2) << 16) | (u(1) << 8) | u(0);
  }
  bool readTag(Tag& t) {
    unsigned char b[8];
    if (!s_.take(b, 8)) return ended_ = true, false;
    const std::uint32_t first = word(b);
    t.second = word(b + 4);
    t.small = (first >> 16) != 0;
    t.type = t.small ? first & 0xffff : first;
    t.bytes = t.small ? first >> 16 : t.second;
    return true;
  }
  // Skips a full-format sub-element's data (padded to 8 bytes).
  bool skipData(const Tag& t) {
    if (t.small || s_.take(nullptr, (t.bytes + 7) / 8 * 8)) return true;
    return ended_ = true, false;
  }
  std::optional<std::string> header(std::uint64_t end, std::uint32_t& matClass,
                                    std::uint64_t& entries);
  std::optional<std::string> dimensions(std::uint64_t end, std::uint64_t& entries);
  std::optional<std::string> children(std::uint64_t end, std::uint32_t matClass,
                                      std::uint64_t entries, int depth);

  ElementStream& s_;
  bool swap_, compressed_;
  bool ended_ = false;
};

std::string subElement(std::uint64_t bytes) {
  return "declares a sub-element (name, dimensions or field names) of " + std::to_string(bytes) +
         " bytes";
}

std::optional<std::string> Walker::array(std::uint64_t room, int depth) {
  const std::uint64_t start = s_.position();
  Tag t;
  if (!readTag(t)) return std::nullopt;
  if (t.type != 14 || t.small) return ended_ = true, std::nullopt;  // not an array: libmatio stops
  if (t.bytes > room - std::min<std::uint64_t>(room, 8))
    return "declares an array of " + std::to_string(t.bytes) + " bytes";
  if (depth > kMaxDepth) return "nests arrays deeper than " + std::to_string(kMaxDepth) + " levels";
  const std::uint64_t end = start + 8 + t.bytes;
  std::uint32_t matClass = 0;
  std::uint64_t entries = 0;
  if (auto what = header(end, matClass, entries); what || ended_) return what;
  // A struct field or cell is read whole by Mat_VarReadInfo: libmatio allocates its
  // elements × the class's size before reading the data, which stores each element
  // in 1 byte at least (MATLAB may store doubles as miUINT8). Top-level arrays are
  // checked when read (matrixOf), with the variable's name.
  const bool numeric =
      matClass == MAT_C_CHAR || (matClass >= MAT_C_DOUBLE && matClass <= MAT_C_UINT64);
  const std::uint64_t left = end - std::min(end, s_.position());
  if (depth > 0 && numeric && entries > left)
    return "declares a struct field or cell of " + std::to_string(entries) + " elements in " +
           std::to_string(left) + " bytes";
  if (auto what = children(end, matClass, entries, depth); what || ended_) return what;
  if (s_.position() < end && !s_.take(nullptr, end - s_.position())) ended_ = true;
  return std::nullopt;
}

// Array flags, dimensions, name; `entries` = the product of the dimensions.
std::optional<std::string> Walker::header(std::uint64_t end, std::uint32_t& matClass,
                                          std::uint64_t& entries) {
  unsigned char flags[16];  // libmatio reads the flags as 16 bytes, whatever their tag says
  if (!s_.take(flags, 16)) return ended_ = true, std::nullopt;
  matClass = word(flags + 8) & 0xff;
  if (auto what = dimensions(end, entries); what || ended_) return what;
  Tag name;
  if (!readTag(name)) return std::nullopt;
  if (!name.small && name.bytes > end - std::min(end, s_.position())) return subElement(name.bytes);
  skipData(name);
  return std::nullopt;
}

// The dimensions as libmatio (1.5) consumes them, which is what positions the rest:
// in a compressed element (InflateRankDims) the byte count is the tag's second word
// even when the first is a small-format tag (a fuzzed tag 0x50000005 0x50000008:
// calloc of 5.3 GB), padded to 8; in an uncompressed one (ReadRankDims) only a
// full-format miINT32 tag has dimensions, bytes / 4 of them, followed by 4 bytes of
// padding when that count is odd — whatever the byte count says (a fuzzed count of 3
// made it read the name tag from the next 4 bytes: malloc of 2.6 GB).
std::optional<std::string> Walker::dimensions(std::uint64_t end, std::uint64_t& entries) {
  Tag dims;
  if (!readTag(dims)) return std::nullopt;
  const std::uint64_t room = end - std::min(end, s_.position());
  std::uint64_t rank = 0, consumed = 0;
  if (compressed_) {
    rank = dims.second / 4;
    consumed = (std::uint64_t{dims.second} + 7) / 8 * 8;
  } else if (!dims.small && dims.type == 5) {
    rank = dims.second / 4;
    consumed = rank * 4 + (rank % 2 == 1 ? 4 : 0);
  }
  if (consumed > room) return "declares " + std::to_string(rank) + " dimensions";
  entries = 1;
  unsigned char b[4];
  for (std::uint64_t k = 0; k < rank; ++k) {
    if (!s_.take(b, 4)) return ended_ = true, std::nullopt;
    entries = saturatingMul<std::uint64_t>(entries, word(b));
  }
  if (!s_.take(nullptr, consumed - rank * 4)) ended_ = true;
  return std::nullopt;
}

// A struct's field names, then its fields, or a cell array's (or function handle's)
// cells: nested arrays.
std::optional<std::string> Walker::children(std::uint64_t end, std::uint32_t matClass,
                                            std::uint64_t entries, int depth) {
  // A function handle is read like a cell array (libmatio's ReadNextFunctionHandle: one
  // pointer per element, then each element as an array; a fuzzed 336-byte file declared
  // 1 x 4294964995, malloc of 34 GB).
  if (matClass != MAT_C_STRUCT && matClass != MAT_C_CELL && matClass != MAT_C_FUNCTION)
    return std::nullopt;
  std::uint64_t count = entries;
  if (matClass == MAT_C_STRUCT) {
    Tag lengthTag, names;
    if (!readTag(lengthTag)) return std::nullopt;
    std::uint64_t nameLength = lengthTag.second;
    if (!lengthTag.small) {
      unsigned char b[8];
      if (lengthTag.bytes > 8 || !s_.take(b, 8)) return ended_ = true, std::nullopt;
      nameLength = word(b);
    }
    if (!readTag(names)) return std::nullopt;
    if (!names.small && names.bytes > end - std::min(end, s_.position()))
      return subElement(names.bytes);
    if (!skipData(names)) return std::nullopt;
    count = nameLength == 0 ? 0 : saturatingMul<std::uint64_t>(entries, names.bytes / nameLength);
  }
  // Each field or cell is an array of at least its 8-byte tag.
  if (count > (end - std::min(end, s_.position())) / 8)
    return "declares a cell or struct array of " + std::to_string(count) + " entries";
  for (std::uint64_t k = 0; k < count; ++k) {
    const std::uint64_t room = end - std::min(end, s_.position());
    if (auto what = array(room, depth + 1); what || ended_) return what;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> checkMatElement(std::FILE* f, long offset, std::uint32_t type,
                                           std::uint32_t bytes, bool swap) {
  if (type != 14 && type != 15) return std::nullopt;
  ElementStream stream(f, offset, type, bytes);
  Walker walker(stream, swap, type == 15);
  const std::uint64_t room =
      type == 15 ? std::uint64_t{unpackLimit().capFor(bytes)} : std::uint64_t{bytes} + 8;
  auto what = walker.array(room, 0);
  if (!what) return std::nullopt;
  // The walk compares with each size's container; the element's own size for context.
  return *what + ", more than its container holds (the element: " + std::to_string(bytes) +
         (type == 15 ? " bytes compressed, at most " + std::to_string(room) + " unpacked)"
                     : " bytes)");
}

}  // namespace pfslam
