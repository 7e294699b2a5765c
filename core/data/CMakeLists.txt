add_library(pfslam_data STATIC
  records.cpp
  robot_model.cpp
  dataset.cpp
  event_stream.cpp
  map_images.h)
pfslam_target_headers(pfslam_data)
target_link_libraries(pfslam_data
  PUBLIC pfslam_geometry pfslam_common Eigen3::Eigen opencv_core
  PRIVATE pfslam_warnings)
