# Test suites for texture/ are registered here with pfslam_add_test().
