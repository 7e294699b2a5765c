// Fuzzes the KAIST calibration text parsers (core/io/kaist_param.h).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "common/error.h"
#include "io/kaist_param.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto guarded = [](auto&& fn) {
    try {
      fn();
    } catch (const pfslam::DataError&) {
    }
  };
  guarded([&] { (void)pfslam::parseKaistExtrinsic(text, "V.txt"); });
  guarded([&] { (void)pfslam::parseKaistEncoder(text, "E.txt"); });
  guarded([&] { (void)pfslam::parseKaistLidar(text, "L.txt").beams(); });
  guarded([&] { (void)pfslam::parseKaistBaseline(text, "S.txt"); });
  return 0;
}
