add_library(pfslam_geometry STATIC
  pose2.cpp)
target_include_directories(pfslam_geometry PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_geometry PUBLIC Eigen3::Eigen PRIVATE pfslam_warnings)
