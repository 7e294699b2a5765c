# Test suites for core/filter/ (the tests mirror core/).
pfslam_add_test(test_particle_filter SOURCES test_particle_filter.cpp
  LIBS pfslam_filter LABELS slam TIMEOUT 60)
