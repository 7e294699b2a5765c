// Fuzzes the gzip/bzip2 readers (core/io/compressed_file.h) with their unpack limit
// (io/unpack_limit.h): any input is read whole (readDecompressed: read, or refused with a
// DataError) or peeked at (peekDecompressed, 4 KiB: never throws), chosen by the input's
// last byte so that each execution unpacks once. Unpacking twice per input halved the
// rate: a bzip2 stream allocates up to 3.6 MB per open (100 kB blocks x 9 x 4 bytes,
// the block-size digit after "BZh"), which under ASan is a fresh mapping every time.
#include "common/error.h"
#include "fuzz_files.h"
#include "io/compressed_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = pfslam::fuzz::writeInput("input.gz", pfslam::fuzz::asText(data, size));
  if (size > 0 && (data[size - 1] & 1) != 0) {
    (void)pfslam::peekDecompressed(file, 4096);
    return 0;
  }
  try {
    (void)pfslam::readDecompressed(file);
  } catch (const pfslam::DataError&) {
  }
  return 0;
}
