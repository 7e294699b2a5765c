add_library(pfslam_filter STATIC
  filter_options.cpp
  log_weights.cpp
  motion_gate.cpp
  resampler.cpp)
target_include_directories(pfslam_filter PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_filter
  PUBLIC pfslam_geometry pfslam_common nlohmann_json::nlohmann_json
  PRIVATE pfslam_warnings)
