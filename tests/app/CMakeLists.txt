# Test suites for app/ are registered here with pfslam_add_test().
