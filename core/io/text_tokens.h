#pragma once
// Allocation-free tokenising of text records: whitespace- or comma-separated fields,
// numbers parsed with std::from_chars (locale independent, no iostreams).
#include <charconv>
#include <cstddef>
#include <string_view>

namespace pfslam {

// Walks the whitespace-separated tokens of one line.
class TokenCursor {
 public:
  explicit TokenCursor(std::string_view line) : rest_(line) {}
  // The next token, empty when the line is exhausted.
  std::string_view next() {
    std::size_t i = 0;
    while (i < rest_.size() && isSpace(rest_[i])) ++i;
    std::size_t j = i;
    while (j < rest_.size() && !isSpace(rest_[j])) ++j;
    const std::string_view tok = rest_.substr(i, j - i);
    rest_.remove_prefix(j);
    return tok;
  }
  bool atEnd() const {
    for (char c : rest_) {
      if (!isSpace(c)) return false;
    }
    return true;
  }
  static bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
  }

 private:
  std::string_view rest_;
};

// Parses the whole token as a double (accepts "nan", "inf"); false on any leftover.
inline bool parseDouble(std::string_view tok, double& value) {
  if (tok.empty()) return false;
  const char* first = tok.data();
  if (*first == '+' && tok.size() > 1 && tok[1] != '-') ++first;  // from_chars: no '+'
  const auto [ptr, ec] = std::from_chars(first, tok.data() + tok.size(), value);
  return ec == std::errc() && ptr == tok.data() + tok.size();
}

// Parses the whole token as an integer of type Int; false on any leftover/overflow.
template <typename Int>
bool parseInteger(std::string_view tok, Int& value) {
  if (tok.empty()) return false;
  const char* first = tok.data();
  if (*first == '+' && tok.size() > 1 && tok[1] != '-') ++first;
  const auto [ptr, ec] = std::from_chars(first, tok.data() + tok.size(), value);
  return ec == std::errc() && ptr == tok.data() + tok.size();
}

// Splits `text` into lines (LF or CRLF); calls fn(line, lineNumber starting at 1).
template <typename Fn>
void forEachLine(std::string_view text, Fn&& fn) {
  std::size_t lineNo = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    fn(line, ++lineNo);
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
}

}  // namespace pfslam
