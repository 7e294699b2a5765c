# Test suites for core/geometry/ (the tests mirror core/).
pfslam_add_test(test_pose2 SOURCES test_pose2.cpp LIBS pfslam_geometry LABELS core TIMEOUT 30)
