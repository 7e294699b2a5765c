// Fuzzes the THOR .mat path over libmatio: MatFile/matrixOf (core/io/mat_reader.h) on
// the variables THOR files hold, and the THOR loader (core/io/thor_loader.h) on the
// file as a joint log; anything is read or refused with a DataError.
#include <matio.h>

#include "common/error.h"
#include "fuzz_files.h"
#include "io/mat_reader.h"
#include "io/thor_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = pfslam::fuzz::writeInput("train_joint0.mat", pfslam::fuzz::asText(data, size));
  try {
    const pfslam::MatFile mat(file);
    for (const char* name : {"ts", "head_angles", "lidar", "pos", "rpy"}) {
      try {
        if (mat.contains(name)) (void)pfslam::matrixOf(mat.read(name).get(), mat.where(name));
      } catch (const pfslam::DataError&) {
      }
    }
  } catch (const pfslam::DataError&) {
  }
  try {
    (void)pfslam::ThorLoader().load(file.string(), {}, {}, {});
  } catch (const pfslam::DataError&) {
  }
  return 0;
}
