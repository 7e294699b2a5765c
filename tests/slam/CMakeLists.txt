# Test suites for slam/ are registered here with pfslam_add_test().
