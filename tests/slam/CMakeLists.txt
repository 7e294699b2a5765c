# Test suites for slam/ are registered here with pfslam_add_test().
pfslam_add_test(test_engine_map SOURCES test_engine_map.cpp
  LIBS pfslam_slam LABELS slam TIMEOUT 60)
pfslam_add_test(test_slam_options SOURCES test_slam_options.cpp
  LIBS pfslam_slam LABELS slam TIMEOUT 60)
target_compile_definitions(test_slam_options PRIVATE PFSLAM_SOURCE_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}")
pfslam_add_test(test_option_schema SOURCES test_option_schema.cpp
  LIBS pfslam_slam LABELS slam TIMEOUT 60)
target_compile_definitions(test_option_schema PRIVATE PFSLAM_SOURCE_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}")
pfslam_add_test(test_slam_engines SOURCES test_slam_engines.cpp
  LIBS pfslam_slam pfslam_sim TBB::tbb LABELS slam TIMEOUT 180)
pfslam_add_test(test_e2e_sim SOURCES test_e2e_sim.cpp
  LIBS pfslam_slam pfslam_sim pfslam_datasets pfslam_eval LABELS slam e2e TIMEOUT 240)
pfslam_add_test(test_e2e_intel SOURCES test_e2e_intel.cpp
  LIBS pfslam_slam pfslam_datasets LABELS slam e2e TIMEOUT 240)
pfslam_add_test(test_rbpf_proposal SOURCES test_rbpf_proposal.cpp
  LIBS pfslam_slam LABELS slam TIMEOUT 60)
pfslam_add_test(test_rbpf_engine SOURCES test_rbpf_engine.cpp
  LIBS pfslam_slam pfslam_sim TBB::tbb LABELS slam TIMEOUT 120)
pfslam_add_test(test_e2e_rbpf_sim SOURCES test_e2e_rbpf_sim.cpp
  LIBS pfslam_slam pfslam_sim pfslam_datasets pfslam_eval LABELS slam e2e TIMEOUT 240)
pfslam_add_test(test_e2e_rbpf_intel SOURCES test_e2e_rbpf_intel.cpp
  LIBS pfslam_slam pfslam_datasets LABELS slam e2e TIMEOUT 120)
pfslam_add_test(test_memory_estimate SOURCES test_memory_estimate.cpp
  LIBS pfslam_slam LABELS slam TIMEOUT 30)
