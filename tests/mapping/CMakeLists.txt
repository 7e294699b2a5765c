# Test suites for core/mapping/ (the tests mirror core/).
pfslam_add_test(test_occupancy_grid SOURCES test_occupancy_grid.cpp
  LIBS pfslam_mapping LABELS slam TIMEOUT 60)
pfslam_add_test(test_rbpf_tiled_grid SOURCES test_rbpf_tiled_grid.cpp
  LIBS pfslam_mapping LABELS slam TIMEOUT 60)
