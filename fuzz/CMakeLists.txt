# libFuzzer targets, one per parser (-DPFSLAM_FUZZ=ON with clang). Run e.g.
#   build/fuzz/fuzz/fuzz_npy fuzz/corpus/npy -max_total_time=60
# The parsers are pure functions of their input; they are compiled here, instrumented
# for coverage and AddressSanitizer, without the rest of pfslam_io.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PFSLAM_FUZZ needs clang (CC=clang CXX=clang++)")
endif()

set(PFSLAM_FUZZ_FLAGS -fsanitize=fuzzer,address -fno-omit-frame-pointer)
set(io ${PROJECT_SOURCE_DIR}/core/io)
add_library(pfslam_fuzz_parsers OBJECT
  ${io}/carmen_line_parser.cpp
  ${io}/npy_header.cpp
  ${io}/npy_array.cpp
  ${io}/compressed_file.cpp
  ${io}/stamped_csv.cpp
  ${io}/kaist_param.cpp)
target_include_directories(pfslam_fuzz_parsers PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_compile_options(pfslam_fuzz_parsers PRIVATE -fsanitize=fuzzer-no-link,address
  -fno-omit-frame-pointer)
target_link_libraries(pfslam_fuzz_parsers PUBLIC Eigen3::Eigen BZip2::BZip2 ZLIB::ZLIB
  PRIVATE pfslam_warnings)

function(pfslam_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${PFSLAM_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address)
  target_link_libraries(${name} PRIVATE pfslam_fuzz_parsers pfslam_warnings)
endfunction()

pfslam_add_fuzzer(fuzz_carmen_line)
pfslam_add_fuzzer(fuzz_npy)
pfslam_add_fuzzer(fuzz_csv)
pfslam_add_fuzzer(fuzz_kaist_param)
