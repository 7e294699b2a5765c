add_library(pfslam_mapping STATIC
  mapping_options.cpp
  prepared_scan.cpp
  occupancy_grid.cpp
  tiled_grid.cpp)
target_include_directories(pfslam_mapping PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_mapping
  PUBLIC pfslam_data pfslam_common nlohmann_json::nlohmann_json
  PRIVATE pfslam_warnings)
