# Test suites for core/mapping/ (the tests mirror core/).
pfslam_add_test(test_occupancy_grid SOURCES test_occupancy_grid.cpp
  LIBS pfslam_mapping LABELS slam TIMEOUT 60)
pfslam_add_test(test_occupancy_tiles SOURCES test_occupancy_tiles.cpp
  LIBS pfslam_mapping LABELS slam TIMEOUT 60)
pfslam_add_test(test_rbpf_tiled_grid SOURCES test_rbpf_tiled_grid.cpp
  LIBS pfslam_mapping LABELS slam TIMEOUT 60)
pfslam_add_test(test_revisit_stamps SOURCES test_revisit_stamps.cpp
  LIBS pfslam_mapping LABELS slam TIMEOUT 60)
