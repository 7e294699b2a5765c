# Test suites for app/ are registered here with pfslam_add_test().
if(PFSLAM_BUILD_GUI)
  pfslam_add_test(test_workbench_window SOURCES test_workbench_window.cpp
    LIBS pfslam_widgets LABELS app TIMEOUT 600 GL)
endif()
