add_library(pfslam_motion STATIC
  motion_options.cpp
  motion_model.cpp)
pfslam_target_headers(pfslam_motion)
target_link_libraries(pfslam_motion
  PUBLIC pfslam_data pfslam_filter nlohmann_json::nlohmann_json
  PRIVATE pfslam_warnings)
