# Test suites for app/ are registered here with pfslam_add_test().
if(PFSLAM_BUILD_GUI)
  pfslam_add_test(test_workbench_window SOURCES test_workbench_window.cpp
    LIBS pfslam_widgets LABELS app TIMEOUT 600 GL)
endif()

# `pfslam run` on the shared ucsd_pr2 folder (no LiDAR): dead reckoning only.
pfslam_add_test(test_cli_no_lidar SOURCES test_cli_no_lidar.cpp
  LIBS pfslam_io LABELS app TIMEOUT 300)

# The .deb built by CPack holds both executables and runs from a staging root.
if(PFSLAM_BUILD_GUI)
  add_test(NAME test_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh
           ${PROJECT_BINARY_DIR})
  set_tests_properties(test_package PROPERTIES LABELS "app" TIMEOUT 600 RUN_SERIAL TRUE)
endif()
