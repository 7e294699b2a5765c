#include "io/npy_header.h"

#include <cstdint>
#include <limits>

#include "common/error.h"
#include "io/text_tokens.h"

namespace pfslam {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw DataError(what);
}

// A cursor over the header dict literal.
class DictCursor {
 public:
  explicit DictCursor(std::string_view s) : s_(s) {}
  void skipSpace() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n')) ++i_;
  }
  bool consume(char c) {
    skipSpace();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void expect(char c, const char* what) {
    if (!consume(c)) fail(std::string("npy header: expected '") + c + "' " + what);
  }
  std::string quoted() {
    skipSpace();
    if (i_ >= s_.size() || (s_[i_] != '\'' && s_[i_] != '"')) fail("npy header: expected a string");
    const char q = s_[i_++];
    const std::size_t end = s_.find(q, i_);
    if (end == std::string_view::npos) fail("npy header: unterminated string");
    std::string out(s_.substr(i_, end - i_));
    i_ = end + 1;
    return out;
  }
  bool boolean() {
    skipSpace();
    for (const auto& [word, value] : {std::pair{"True", true}, std::pair{"False", false}}) {
      const std::string_view w(word);
      if (s_.substr(i_, w.size()) == w) {
        i_ += w.size();
        return value;
      }
    }
    fail("npy header: expected True or False for 'fortran_order'");
  }
  std::vector<std::size_t> tuple() {
    expect('(', "to open 'shape'");
    std::vector<std::size_t> dims;
    while (!consume(')')) {
      skipSpace();
      std::size_t j = i_;
      while (j < s_.size() && s_[j] >= '0' && s_[j] <= '9') ++j;
      std::size_t d = 0;
      if (!parseInteger(s_.substr(i_, j - i_), d))
        fail("npy header: expected an integer in 'shape'");
      dims.push_back(d);
      i_ = j;
      if (dims.size() > 32) fail("npy header: more than 32 dimensions");
      if (!consume(',')) {
        expect(')', "to close 'shape'");
        break;
      }
    }
    return dims;
  }
  // Skips a value of an unknown key (strings, numbers, tuples, booleans).
  void skipValue() {
    skipSpace();
    int depth = 0;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\'' || c == '"') {
        quoted();
        continue;
      }
      if (c == '(' || c == '[' || c == '{') ++depth;
      if (c == ')' || c == ']' || c == '}') {
        if (depth == 0) return;
        --depth;
      }
      if (c == ',' && depth == 0) return;
      ++i_;
    }
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

void setType(NpyHeader& h) {
  const std::string& d = h.descr;
  if (d.size() < 3) fail("npy header: unsupported dtype '" + d + "'");
  const char order = d[0];
  if (order != '<' && order != '>' && order != '|' && order != '=') {
    fail("npy header: unsupported byte order in dtype '" + d + "'");
  }
  h.bigEndian = order == '>';
  const std::string code = d.substr(1);
  struct Known {
    const char* code;
    NpyType type;
    std::size_t size;
  };
  static constexpr Known kKnown[] = {{"f8", NpyType::Float64, 8}, {"f4", NpyType::Float32, 4},
                                     {"i2", NpyType::Int16, 2},   {"i4", NpyType::Int32, 4},
                                     {"i8", NpyType::Int64, 8},   {"u2", NpyType::UInt16, 2},
                                     {"u1", NpyType::UInt8, 1},   {"b1", NpyType::Bool, 1}};
  for (const Known& k : kKnown) {
    if (code == k.code) {
      h.type = k.type;
      h.itemSize = k.size;
      if (k.size == 1) h.bigEndian = false;
      return;
    }
  }
  fail("npy header: unsupported dtype '" + d +
       "' (expected one of f8 f4 i2 i4 i8 u2 u1 b1 with byte order < > | =)");
}

std::uint32_t readLength(std::string_view b, int major) {
  const auto u8 = [&](std::size_t i) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(b[i]));
  };
  if (major == 1) return u8(8) | (u8(9) << 8);
  if (b.size() < 12) fail("npy header: truncated before the header length");
  return u8(8) | (u8(9) << 8) | (u8(10) << 16) | (u8(11) << 24);
}

}  // namespace

std::size_t NpyHeader::elementCount() const {
  std::size_t n = 1;
  for (std::size_t d : shape) n *= d;
  return n;
}

std::string NpyHeader::shapeString() const {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    s += (i ? ", " : "") + std::to_string(shape[i]);
  }
  return s + (shape.size() == 1 ? ",)" : ")");
}

std::string npyTypeName(NpyType t) {
  switch (t) {
    case NpyType::Float64:
      return "float64";
    case NpyType::Float32:
      return "float32";
    case NpyType::Int16:
      return "int16";
    case NpyType::Int32:
      return "int32";
    case NpyType::Int64:
      return "int64";
    case NpyType::UInt16:
      return "uint16";
    case NpyType::UInt8:
      return "uint8";
    case NpyType::Bool:
      return "bool";
  }
  return "?";
}

NpyHeader parseNpyHeader(std::string_view b) {
  if (b.size() < 10 || b.substr(0, 6) != "\x93NUMPY") {
    fail("not an npy array: expected the magic \\x93NUMPY");
  }
  const int major = static_cast<unsigned char>(b[6]);
  if (major < 1 || major > 3)
    fail("npy header: unsupported format version " + std::to_string(major));
  const std::size_t prefix = major == 1 ? 10 : 12;
  const std::size_t len = readLength(b, major);
  if (b.size() < prefix + len)
    fail("npy header: truncated (header length " + std::to_string(len) + ")");
  NpyHeader h;
  h.dataOffset = prefix + len;
  DictCursor c(b.substr(prefix, len));
  bool haveDescr = false, haveOrder = false, haveShape = false;
  c.expect('{', "to open the header dict");
  while (!c.consume('}')) {
    const std::string key = c.quoted();
    c.expect(':', "after a key");
    if (key == "descr") {
      h.descr = c.quoted();
      setType(h);
      haveDescr = true;
    } else if (key == "fortran_order") {
      h.fortranOrder = c.boolean();
      haveOrder = true;
    } else if (key == "shape") {
      h.shape = c.tuple();
      haveShape = true;
    } else {
      c.skipValue();
    }
    if (!c.consume(',')) {
      c.expect('}', "to close the header dict");
      break;
    }
  }
  if (!haveDescr || !haveOrder || !haveShape) {
    fail("npy header: expected the keys 'descr', 'fortran_order' and 'shape'");
  }
  std::size_t bytes = h.itemSize;
  for (std::size_t d : h.shape) {
    if (d != 0 && bytes > std::numeric_limits<std::size_t>::max() / 4 / d) {
      fail("npy header: shape " + h.shapeString() + " is too large");
    }
    bytes *= d;
  }
  return h;
}

}  // namespace pfslam
