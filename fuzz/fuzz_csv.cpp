// Fuzzes the time-stamped CSV reader (core/io/stamped_csv.h).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "common/error.h"
#include "io/stamped_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (std::size_t columns : {std::size_t(0), std::size_t(2), std::size_t(3)}) {
    try {
      const pfslam::StampedCsv csv = pfslam::parseStampedCsv(text, "fuzz.csv", columns);
      if (!csv.times.empty()) (void)csv.at(csv.times.size() - 1, csv.columns - 1);
    } catch (const pfslam::DataError&) {
    }
  }
  return 0;
}
