# Test suites for scene/ are registered here with pfslam_add_test().
