# Test suites for core/motion/ (the tests mirror core/).
pfslam_add_test(test_motion_model SOURCES test_motion_model.cpp
  LIBS pfslam_motion LABELS slam TIMEOUT 60)
