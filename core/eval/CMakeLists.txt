add_library(pfslam_eval STATIC
  relations.cpp
  trajectory_metrics.cpp
  map_agreement.cpp)
pfslam_target_headers(pfslam_eval)
target_link_libraries(pfslam_eval PUBLIC pfslam_data PRIVATE pfslam_warnings)
