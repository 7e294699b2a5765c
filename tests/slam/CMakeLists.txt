# Test suites for slam/ are registered here with pfslam_add_test().
pfslam_add_test(test_occupancy_grid SOURCES test_occupancy_grid.cpp
  LIBS pfslam_mapping LABELS slam TIMEOUT 60)
pfslam_add_test(test_particle_filter SOURCES test_particle_filter.cpp
  LIBS pfslam_filter LABELS slam TIMEOUT 60)
pfslam_add_test(test_motion_model SOURCES test_motion_model.cpp
  LIBS pfslam_motion LABELS slam TIMEOUT 60)
pfslam_add_test(test_correlation SOURCES test_correlation.cpp
  LIBS pfslam_observation LABELS slam TIMEOUT 60)
pfslam_add_test(test_engine_map SOURCES test_engine_map.cpp
  LIBS pfslam_slam LABELS slam TIMEOUT 60)
pfslam_add_test(test_slam_options SOURCES test_slam_options.cpp
  LIBS pfslam_slam LABELS slam TIMEOUT 60)
target_compile_definitions(test_slam_options PRIVATE PFSLAM_SOURCE_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}")
pfslam_add_test(test_result_writers SOURCES test_result_writers.cpp
  LIBS pfslam_export pfslam_io pfslam_eval LABELS slam TIMEOUT 60)
pfslam_add_test(test_slam_engines SOURCES test_slam_engines.cpp
  LIBS pfslam_slam pfslam_sim TBB::tbb LABELS slam TIMEOUT 180)
pfslam_add_test(test_e2e_sim SOURCES test_e2e_sim.cpp
  LIBS pfslam_slam pfslam_sim LABELS slam e2e TIMEOUT 240)
pfslam_add_test(test_e2e_intel SOURCES test_e2e_intel.cpp
  LIBS pfslam_slam pfslam_datasets LABELS slam e2e TIMEOUT 240)
pfslam_add_test(test_rbpf_tiled_grid SOURCES test_rbpf_tiled_grid.cpp
  LIBS pfslam_mapping LABELS slam TIMEOUT 60)
pfslam_add_test(test_rbpf_proposal SOURCES test_rbpf_proposal.cpp
  LIBS pfslam_slam LABELS slam TIMEOUT 60)
pfslam_add_test(test_rbpf_engine SOURCES test_rbpf_engine.cpp
  LIBS pfslam_slam pfslam_sim TBB::tbb LABELS slam TIMEOUT 120)
pfslam_add_test(test_e2e_rbpf_sim SOURCES test_e2e_rbpf_sim.cpp
  LIBS pfslam_slam pfslam_sim LABELS slam e2e TIMEOUT 120)
pfslam_add_test(test_e2e_rbpf_intel SOURCES test_e2e_rbpf_intel.cpp
  LIBS pfslam_slam pfslam_datasets LABELS slam e2e TIMEOUT 120)
pfslam_add_test(test_memory_estimate SOURCES test_memory_estimate.cpp
  LIBS pfslam_slam LABELS slam TIMEOUT 30)
pfslam_add_test(test_wide_matcher SOURCES test_wide_matcher.cpp
  LIBS pfslam_observation LABELS slam TIMEOUT 60)
