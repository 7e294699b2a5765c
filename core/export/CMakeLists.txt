# pfslam_export: writers of engine results — map PGM + YAML (map_writer), TUM
# trajectories (tum_writer), the run report JSON (report_writer). All atomic
# (common/atomic_file.h). Loaders (io/) do not depend on it.
add_library(pfslam_export STATIC
  map_writer.cpp
  tum_writer.cpp
  report_writer.cpp)
pfslam_target_headers(pfslam_export)
target_link_libraries(pfslam_export
  PUBLIC pfslam_data pfslam_geometry nlohmann_json::nlohmann_json
  PRIVATE pfslam_common pfslam_warnings)
