# Test suites for widgets/ are registered here with pfslam_add_test().
