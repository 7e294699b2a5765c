// Fuzzes the CARMEN line parser (core/io/carmen_line_parser.h): any input either
// parses or throws DataError; nothing else may escape or crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "common/error.h"
#include "io/carmen_line_parser.h"
#include "io/text_tokens.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  pfslam::CarmenRecord record;
  pfslam::forEachLine(text, [&](std::string_view line, std::size_t) {
    try {
      pfslam::parseCarmenLine(line, record);
    } catch (const pfslam::DataError&) {
    }
  });
  return 0;
}
