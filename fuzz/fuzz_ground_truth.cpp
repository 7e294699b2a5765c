// Fuzzes the simulator's ground truth (core/io/ground_truth_reader.h): groundtruth.json,
// the TUM trajectory and the PNG rasters it names, written from a "@@@ path" archive.
#include "common/error.h"
#include "fuzz_files.h"
#include "io/ground_truth_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto folder = pfslam::fuzz::writeFolder(pfslam::fuzz::asText(data, size));
  try {
    (void)pfslam::readSimGroundTruth(folder);
  } catch (const pfslam::DataError&) {
  }
  return 0;
}
