pfslam_add_test(test_data_locator SOURCES test_data_locator.cpp LIBS pfslam_common LABELS core TIMEOUT 30)
pfslam_add_test(test_pose2 SOURCES test_pose2.cpp LIBS pfslam_geometry LABELS core TIMEOUT 30)
pfslam_add_test(test_event_stream SOURCES test_event_stream.cpp LIBS pfslam_data LABELS core TIMEOUT 30)
pfslam_add_test(test_atomic_file SOURCES test_atomic_file.cpp LIBS pfslam_common LABELS core TIMEOUT 30)
pfslam_add_test(test_run_folder SOURCES test_run_folder.cpp LIBS pfslam_common LABELS core TIMEOUT 30)
# The layer rule of DESIGN.md over the #include lines and the link graph (a script:
# scripts/check_layers.py; this test also plants violations and expects them named).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME test_layers COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/test_layers.py
         ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(test_layers PROPERTIES LABELS core TIMEOUT 120)
