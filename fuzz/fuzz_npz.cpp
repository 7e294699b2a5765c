// Fuzzes the npz container as a whole (core/io/npz_reader.h: zip directory, member
// sizes, deflate, CRC, .npy headers and shapes): every member is read and converted.
#include "common/error.h"
#include "fuzz_files.h"
#include "io/npz_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = pfslam::fuzz::writeInput("input.npz", pfslam::fuzz::asText(data, size));
  try {
    const pfslam::NpzReader reader(file);
    for (const std::string& name : reader.names()) {
      try {
        const pfslam::NpyArray a = reader.read(name);
        if (a.size() < (1u << 20)) (void)a.toDouble();
      } catch (const pfslam::DataError&) {
      }
    }
  } catch (const pfslam::DataError&) {
  }
  return 0;
}
