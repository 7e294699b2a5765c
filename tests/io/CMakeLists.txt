# Test suites for io/ are registered here with pfslam_add_test().
