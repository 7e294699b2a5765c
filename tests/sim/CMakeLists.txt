# Test suites for sim/ are registered here with pfslam_add_test().
