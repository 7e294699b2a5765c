// Fuzzes the .npy header parser and array conversion (core/io/npy_array.h): any input
// either converts or throws DataError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.h"
#include "io/npy_array.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const pfslam::NpyArray a(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    if (a.size() < (1u << 20)) {
      (void)a.toDouble();
      (void)a.toFloat();
    }
    a.requireShape({-1, 3});
  } catch (const pfslam::DataError&) {
  }
  return 0;
}
