add_library(pfslam_geometry STATIC
  pose2.cpp)
pfslam_target_headers(pfslam_geometry)
target_link_libraries(pfslam_geometry PUBLIC Eigen3::Eigen PRIVATE pfslam_warnings)
