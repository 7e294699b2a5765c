add_library(pfslam_filter STATIC
  filter_options.cpp
  local_mean.cpp
  log_weights.cpp
  motion_gate.cpp
  resampler.cpp)
pfslam_target_headers(pfslam_filter)
target_link_libraries(pfslam_filter
  PUBLIC pfslam_geometry pfslam_common nlohmann_json::nlohmann_json
  PRIVATE pfslam_warnings)
