# Test suites for core/observation/ (the tests mirror core/).
pfslam_add_test(test_correlation SOURCES test_correlation.cpp
  LIBS pfslam_observation LABELS slam TIMEOUT 60)
pfslam_add_test(test_correlation_tiles SOURCES test_correlation_tiles.cpp
  LIBS pfslam_observation LABELS slam TIMEOUT 60)
pfslam_add_test(test_wide_matcher SOURCES test_wide_matcher.cpp
  LIBS pfslam_observation LABELS slam TIMEOUT 60)
pfslam_add_test(test_shift_degeneracy SOURCES test_shift_degeneracy.cpp
  LIBS pfslam_observation LABELS slam TIMEOUT 60)
