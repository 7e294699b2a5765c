# Test suites for core/common/ (the tests mirror core/).
pfslam_add_test(test_data_locator SOURCES test_data_locator.cpp LIBS pfslam_common LABELS core TIMEOUT 30)
pfslam_add_test(test_atomic_file SOURCES test_atomic_file.cpp LIBS pfslam_common LABELS core TIMEOUT 30)
pfslam_add_test(test_run_folder SOURCES test_run_folder.cpp LIBS pfslam_common LABELS core TIMEOUT 30)
