add_library(pfslam_common STATIC
  error.cpp
  data_locator.cpp
  atomic_file.cpp
  run_folder.cpp
  version.cpp
  option_schema.cpp)
pfslam_target_headers(pfslam_common)
target_compile_features(pfslam_common PUBLIC cxx_std_20)
target_compile_definitions(pfslam_common PRIVATE
  PFSLAM_VERSION_STRING="${PROJECT_VERSION}"
  PFSLAM_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
# TBB is public: common/parallel_for.h is the one way core code runs parallel loops.
target_link_libraries(pfslam_common PUBLIC Threads::Threads TBB::tbb PRIVATE pfslam_warnings)
