add_library(pfslam_mapping STATIC
  mapping_options.cpp
  prepared_scan.cpp
  occupancy_grid.cpp
  tiled_grid.cpp
  revisit_stamps.cpp)
pfslam_target_headers(pfslam_mapping)
target_link_libraries(pfslam_mapping
  PUBLIC pfslam_data pfslam_common nlohmann_json::nlohmann_json
  PRIVATE pfslam_warnings)
