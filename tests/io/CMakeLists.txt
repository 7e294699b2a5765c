# Test suites for io/ are registered here with pfslam_add_test().
pfslam_add_test(test_carmen_loader SOURCES test_carmen_loader.cpp
  LIBS pfslam_datasets BZip2::BZip2 ZLIB::ZLIB LABELS io TIMEOUT 120)
pfslam_add_test(test_npz_reader SOURCES test_npz_reader.cpp
  LIBS pfslam_io PkgConfig::LIBZIP LABELS io TIMEOUT 60)
pfslam_add_test(test_ece276a_loader SOURCES test_ece276a_loader.cpp
  LIBS pfslam_datasets PkgConfig::LIBZIP opencv_imgcodecs LABELS io TIMEOUT 60)
pfslam_add_test(test_thor_loader SOURCES test_thor_loader.cpp
  LIBS pfslam_datasets PkgConfig::MATIO ZLIB::ZLIB LABELS io TIMEOUT 60)
pfslam_add_test(test_kaist_loader SOURCES test_kaist_loader.cpp
  LIBS pfslam_datasets opencv_imgcodecs LABELS io TIMEOUT 60)
pfslam_add_test(test_loader_registry SOURCES test_loader_registry.cpp
  LIBS pfslam_datasets PkgConfig::LIBZIP LABELS io TIMEOUT 120)
pfslam_add_test(test_info_command SOURCES test_info_command.cpp
  LIBS pfslam_io PkgConfig::LIBZIP LABELS io TIMEOUT 120)
add_dependencies(test_info_command pfslam)
pfslam_add_test(test_unpack_limit SOURCES test_unpack_limit.cpp
  LIBS pfslam_io PkgConfig::LIBZIP BZip2::BZip2 ZLIB::ZLIB LABELS io TIMEOUT 60)
pfslam_add_test(test_dataset_cache SOURCES test_dataset_cache.cpp
  LIBS pfslam_datasets LABELS io TIMEOUT 60)
pfslam_add_test(test_ground_truth_reader SOURCES test_ground_truth_reader.cpp
  LIBS pfslam_io LABELS io TIMEOUT 60)
