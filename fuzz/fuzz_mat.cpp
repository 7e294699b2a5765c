// Fuzzes the THOR .mat path over libmatio: MatFile/matrixOf (core/io/mat_reader.h) on
// the variables THOR files hold, and the THOR loader (core/io/thor_loader.h) on the
// input as both files of a run (train_lidar0.mat with its struct array `lidar`,
// train_joint0.mat with ts and head_angles); anything is read or refused with a
// DataError, and no declared size is allocated before it is checked against the file.
#include <matio.h>

#include "common/error.h"
#include "fuzz_files.h"
#include "io/mat_reader.h"
#include "io/thor_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto bytes = pfslam::fuzz::asText(data, size);
  const auto joint = pfslam::fuzz::writeInput("train_joint0.mat", bytes);
  const auto lidar = pfslam::fuzz::writeInput("train_lidar0.mat", bytes);
  try {
    const pfslam::MatFile mat(joint);
    for (const char* name : {"ts", "head_angles", "pos", "rpy"}) {
      try {
        if (mat.contains(name)) (void)pfslam::matrixOf(mat.read(name).get(), mat.where(name));
      } catch (const pfslam::DataError&) {
      }
    }
  } catch (const pfslam::DataError&) {
  }
  try {
    (void)pfslam::ThorLoader().load(lidar.string(), {}, {}, {});
  } catch (const pfslam::DataError&) {
  }
  return 0;
}
