pfslam_add_test(test_data_locator SOURCES test_data_locator.cpp LIBS pfslam_common LABELS core TIMEOUT 30)
pfslam_add_test(test_pose2 SOURCES test_pose2.cpp LIBS pfslam_geometry LABELS core TIMEOUT 30)
pfslam_add_test(test_event_stream SOURCES test_event_stream.cpp LIBS pfslam_data LABELS core TIMEOUT 30)
pfslam_add_test(test_atomic_file SOURCES test_atomic_file.cpp LIBS pfslam_common LABELS core TIMEOUT 30)
