// Fuzzes KAIST folders (core/io/kaist_loader.h): param/ calibration files and the
// sensor_data/ CSV streams, written from a "@@@ path" archive (fuzz_files.h).
#include "common/error.h"
#include "fuzz_files.h"
#include "io/kaist_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto folder = pfslam::fuzz::writeFolder(pfslam::fuzz::asText(data, size));
  try {
    (void)pfslam::KaistLoader().load(folder.string(), {}, {}, {});
  } catch (const pfslam::DataError&) {
  }
  return 0;
}
