# Test suites for io/ are registered here with pfslam_add_test().
pfslam_add_test(test_carmen_loader SOURCES test_carmen_loader.cpp
  LIBS pfslam_io BZip2::BZip2 ZLIB::ZLIB LABELS io TIMEOUT 120)
