#pragma once
// Reader of time-stamped numeric CSV (KAIST sensor_data/*.csv): each line
// "timestamp,v1,…,vK" with an integer time stamp in nanoseconds and K numbers.
// Pure function of the text (fuzzed in fuzz/fuzz_csv.cpp).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pfslam {

struct StampedCsv {
  std::size_t columns = 0;     // K values per row (time stamp excluded)
  std::vector<double> times;   // seconds (ns · 1e-9)
  std::vector<double> values;  // row-major, times.size() × columns
  double at(std::size_t row, std::size_t col) const { return values[row * columns + col]; }
};

// Parses `text`; `where` names the file in messages. `columns` = 0 takes K from the
// first row. Blank lines are skipped; a first line whose time stamp field is not a
// number is a header and skipped. Throws DataError "<where>:<line>: …" for a wrong
// field count, a non-numeric field (nan/inf are numbers: callers check), or a time stamp earlier
// than the previous one.
StampedCsv parseStampedCsv(std::string_view text, const std::string& where,
                           std::size_t columns = 0);

}  // namespace pfslam
