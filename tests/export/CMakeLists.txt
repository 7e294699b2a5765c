# Test suites for core/export/ (the tests mirror core/).
pfslam_add_test(test_result_writers SOURCES test_result_writers.cpp
  LIBS pfslam_export pfslam_io pfslam_eval LABELS slam TIMEOUT 60)
