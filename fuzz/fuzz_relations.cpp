// Fuzzes relations files (core/eval/relations.h, Kümmerle et al. 2009 format).
#include "common/error.h"
#include "eval/relations.h"
#include "fuzz_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = pfslam::fuzz::writeInput("input.relations", pfslam::fuzz::asText(data, size));
  try {
    (void)pfslam::readRelations(file);
  } catch (const pfslam::DataError&) {
  }
  return 0;
}
