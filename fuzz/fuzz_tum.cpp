// Fuzzes TUM trajectories as `pfslam eval` reads them (core/io/trajectory_io.h).
#include "common/error.h"
#include "fuzz_files.h"
#include "io/tum_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = pfslam::fuzz::writeInput("input.tum", pfslam::fuzz::asText(data, size));
  try {
    (void)pfslam::readTumTrajectory(file);
  } catch (const pfslam::DataError&) {
  }
  return 0;
}
