add_library(pfslam_slam STATIC
  slam_options.cpp
  preset_migration.cpp
  options_reference.cpp
  engine_map.cpp
  dead_reckoning_engine.cpp
  particle_slam_engine.cpp
  rbpf_options.cpp
  rbpf_proposal.cpp
  rbpf_engine.cpp
  engine_factory.cpp
  run_session.cpp
  run_report.cpp
  memory_estimate.cpp)
pfslam_target_headers(pfslam_slam)
target_compile_definitions(pfslam_slam PRIVATE
  PFSLAM_SOURCE_PRESETS_DIR="${PROJECT_SOURCE_DIR}/resources/presets"
  PFSLAM_INSTALL_PRESETS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/pfslam/presets")
target_link_libraries(pfslam_slam
  PUBLIC pfslam_data pfslam_eval pfslam_motion pfslam_mapping pfslam_observation pfslam_filter
         pfslam_texture
         nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb pfslam_warnings)
