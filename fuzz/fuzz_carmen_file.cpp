// Fuzzes whole CARMEN logs (core/io/carmen_loader.h): multi-line state such as PARAM
// lines, time order, odometry joined to scans.
#include "common/error.h"
#include "fuzz_files.h"
#include "io/carmen_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = pfslam::fuzz::writeInput("input.clf", pfslam::fuzz::asText(data, size));
  try {
    (void)pfslam::CarmenLoader().load(file.string(), {}, {}, {});
  } catch (const pfslam::DataError&) {
  }
  return 0;
}
