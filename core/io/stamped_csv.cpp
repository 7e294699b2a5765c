#include "io/stamped_csv.h"

#include "common/error.h"
#include "io/text_tokens.h"

namespace pfslam {
namespace {

std::string_view trimField(std::string_view s) {
  while (!s.empty() && TokenCursor::isSpace(s.front())) s.remove_prefix(1);
  while (!s.empty() && TokenCursor::isSpace(s.back())) s.remove_suffix(1);
  return s;
}

// Splits on ','; returns false at the end of the line.
bool nextField(std::string_view& rest, std::string_view& field, bool& done) {
  if (done) return false;
  const std::size_t comma = rest.find(',');
  field = trimField(rest.substr(0, comma));
  if (comma == std::string_view::npos) {
    done = true;
  } else {
    rest.remove_prefix(comma + 1);
  }
  return true;
}

}  // namespace

StampedCsv parseStampedCsv(std::string_view text, const std::string& where, std::size_t columns) {
  StampedCsv csv;
  csv.columns = columns;
  std::int64_t previous = INT64_MIN;
  forEachLine(text, [&](std::string_view line, std::size_t lineNo) {
    if (trimField(line).empty()) return;
    const auto fail = [&](const std::string& what) {
      throw DataError(where + ":" + std::to_string(lineNo) + ": " + what);
    };
    std::string_view rest = line, field;
    bool done = false;
    nextField(rest, field, done);
    std::int64_t ns = 0;
    if (!parseInteger(field, ns)) {
      if (lineNo == 1 && csv.times.empty()) return;  // header
      fail("time stamp is not an integer (ns): '" + std::string(field.substr(0, 40)) + "'");
    }
    if (ns < previous) {
      fail("time stamp " + std::to_string(ns) + " is earlier than the previous one (" +
           std::to_string(previous) + "); expected non-decreasing time stamps");
    }
    previous = ns;
    std::size_t k = 0;
    for (; nextField(rest, field, done); ++k) {
      double v = 0.0;
      if (!parseDouble(field, v)) {
        fail("field " + std::to_string(k + 2) + " is not a number: '" +
             std::string(field.substr(0, 40)) + "'");
      }
      csv.values.push_back(v);
    }
    if (csv.columns == 0 && csv.times.empty()) csv.columns = k;
    if (k != csv.columns || k == 0) {
      fail("expected " + std::to_string(csv.columns) + " values after the time stamp, got " +
           std::to_string(k));
    }
    csv.times.push_back(static_cast<double>(ns) * 1e-9);
  });
  return csv;
}

}  // namespace pfslam
