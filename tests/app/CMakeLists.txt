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

# `pfslam run` resource limits and crash-consistent output folders (run as subprocesses).
pfslam_add_test(test_cli_limits SOURCES test_cli_limits.cpp LIBS pfslam_common Qt6::Core
  LABELS app TIMEOUT 300)
add_dependencies(test_cli_limits pfslam)
# Bad arguments to run/eval (--start, empty references, --set) exit 2 with a message.
pfslam_add_test(test_cli_input_errors SOURCES test_cli_input_errors.cpp LIBS Qt6::Core
  LABELS app TIMEOUT 300)
add_dependencies(test_cli_input_errors pfslam)
pfslam_add_test(test_cli_options SOURCES test_cli_options.cpp
  LIBS pfslam_common nlohmann_json::nlohmann_json Qt6::Core LABELS app TIMEOUT 120)
target_compile_definitions(test_cli_options PRIVATE PFSLAM_SOURCE_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli_options pfslam)
pfslam_add_test(test_run_kill SOURCES test_run_kill.cpp
  LIBS pfslam_common nlohmann_json::nlohmann_json LABELS app TIMEOUT 300)
add_dependencies(test_run_kill pfslam)
# GUI soak (issue 16): bounded rounds (PFSLAM_SOAK_ITERATIONS, default 24) of run/edit/
# restart/pause/step/export/engines/open, RSS and VTK log checked.
if(PFSLAM_BUILD_GUI)
  pfslam_add_test(test_gui_soak SOURCES test_gui_soak.cpp LIBS pfslam_widgets
    LABELS app soak TIMEOUT 900 GL)
  # One test function runs every round: Qt Test's own watchdog (300 s by default) would
  # end it under a loaded machine before ctest's TIMEOUT does.
  set_property(TEST test_gui_soak APPEND PROPERTY ENVIRONMENT QTEST_FUNCTION_TIMEOUT=870000)
endif()
