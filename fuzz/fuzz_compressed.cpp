// Fuzzes the gzip/bzip2 readers (core/io/compressed_file.h) with their unpack limit
// (io/unpack_limit.h): any input is read, or refused with a DataError.
#include "common/error.h"
#include "fuzz_files.h"
#include "io/compressed_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = pfslam::fuzz::writeInput("input.gz", pfslam::fuzz::asText(data, size));
  try {
    (void)pfslam::readDecompressed(file);
  } catch (const pfslam::DataError&) {
  }
  (void)pfslam::peekDecompressed(file, 4096);
  return 0;
}
