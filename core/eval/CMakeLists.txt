add_library(pfslam_eval STATIC
  relations.cpp
  trajectory_metrics.cpp
  map_agreement.cpp)
target_include_directories(pfslam_eval PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_eval PUBLIC pfslam_data PRIVATE pfslam_warnings)
