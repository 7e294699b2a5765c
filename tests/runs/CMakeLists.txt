# Test suites for core/runs/ (the tests mirror core/).
pfslam_add_test(test_run_store SOURCES test_run_store.cpp
  LIBS pfslam_runs pfslam_slam pfslam_datasets pfslam_eval pfslam_common LABELS slam TIMEOUT 120)
