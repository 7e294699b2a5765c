# Test suites for sim/ (and the npz writer it exports with) registered with pfslam_add_test().
pfslam_add_test(test_sim_world SOURCES test_sim_world.cpp
  LIBS pfslam_sim opencv_imgproc LABELS core TIMEOUT 120)
pfslam_add_test(test_sim_path SOURCES test_sim_path.cpp
  LIBS pfslam_sim LABELS core TIMEOUT 120)
pfslam_add_test(test_sim_sensors SOURCES test_sim_sensors.cpp
  LIBS pfslam_sim LABELS core TIMEOUT 120)
pfslam_add_test(test_sim_rgbd SOURCES test_sim_rgbd.cpp
  LIBS pfslam_sim LABELS core TIMEOUT 120)
pfslam_add_test(test_sim_random SOURCES test_sim_random.cpp
  LIBS pfslam_sim pfslam_filter LABELS core TIMEOUT 60)
pfslam_add_test(test_npz_writer SOURCES test_npz_writer.cpp
  LIBS pfslam_io LABELS core TIMEOUT 60)
pfslam_add_test(test_sim_export SOURCES test_sim_export.cpp
  LIBS pfslam_sim pfslam_datasets pfslam_io pfslam_texture opencv_imgcodecs LABELS core TIMEOUT 180)
add_dependencies(test_sim_export pfslam)
pfslam_add_test(test_sim_scenarios SOURCES test_sim_scenarios.cpp
  LIBS pfslam_sim LABELS core TIMEOUT 300)
pfslam_add_test(test_scenario_export SOURCES test_scenario_export.cpp
  LIBS pfslam_sim pfslam_datasets pfslam_io pfslam_eval LABELS core TIMEOUT 300)
add_dependencies(test_scenario_export pfslam)
