# libFuzzer targets, one per parser (-DPFSLAM_FUZZ=ON with clang, the `asan` preset;
# `scripts/fuzz [SECONDS]` builds target pfslam_fuzzers there and runs them all on their
# corpora). With PFSLAM_FUZZ core/ is compiled with coverage instrumentation, and
# everything with ASan and UBSan (top-level CMakeLists.txt), so the targets link the
# same libraries the asan test suites do. Targets that read files
# write their input to /dev/shm first (fuzz_files.h). Seed corpora: the small committed
# ones in fuzz/corpus/ plus those scripts/fuzz-corpus generates in build/asan/corpus/.
add_custom_target(pfslam_fuzzers)
function(pfslam_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN} pfslam_warnings)
  add_dependencies(pfslam_fuzzers ${name})
endfunction()

# Single parsers (pure functions of their input).
pfslam_add_fuzzer(fuzz_carmen_line pfslam_io)
pfslam_add_fuzzer(fuzz_npy pfslam_io)
pfslam_add_fuzzer(fuzz_csv pfslam_io)
pfslam_add_fuzzer(fuzz_kaist_param pfslam_io)
# Whole files and folders.
pfslam_add_fuzzer(fuzz_compressed pfslam_io)
pfslam_add_fuzzer(fuzz_npz pfslam_io)
pfslam_add_fuzzer(fuzz_mat pfslam_io PkgConfig::MATIO)
pfslam_add_fuzzer(fuzz_carmen_file pfslam_io)
pfslam_add_fuzzer(fuzz_kaist_folder pfslam_io)
pfslam_add_fuzzer(fuzz_ground_truth pfslam_io)
pfslam_add_fuzzer(fuzz_tum pfslam_io)
pfslam_add_fuzzer(fuzz_relations pfslam_eval pfslam_io)
pfslam_add_fuzzer(fuzz_options_json pfslam_slam pfslam_io)
