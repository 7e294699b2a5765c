# pfslam_io: dataset loaders (one file each) + LoaderRegistry, npz/npy reader and
# writer, TUM reader. Depends on neither the simulator nor the writers of engine results
# (export/); datasets/ registers the simulator beside these loaders.
add_library(pfslam_io STATIC
  compressed_file.cpp
  unpack_limit.cpp
  load_options.cpp
  carmen_line_parser.cpp
  carmen_loader.cpp
  npy_header.cpp
  npy_array.cpp
  npz_reader.cpp
  npz_writer.cpp
  ece276a_loader.cpp
  ground_truth_reader.cpp
  mat_reader.cpp
  mat_element_check.cpp
  thor_loader.cpp
  kaist_param.cpp
  stamped_csv.cpp
  kaist_loader.cpp
  dataset_summary.cpp
  laser_usability.cpp
  dataset_cache.cpp
  loader_registry.cpp
  tum_reader.cpp)
pfslam_target_headers(pfslam_io)
target_link_libraries(pfslam_io
  PUBLIC pfslam_data
  PRIVATE BZip2::BZip2 ZLIB::ZLIB PkgConfig::LIBZIP PkgConfig::MATIO pfslam_warnings)
# Ground truth beside simulated ECE276A folders is read with OpenCV (PNG rasters).
target_link_libraries(pfslam_io PRIVATE opencv_imgcodecs)
target_link_libraries(pfslam_io PUBLIC nlohmann_json::nlohmann_json)
# libdeflate (Debian libdeflate-dev, scripts/setup-deps): the npz reader inflates
# deflated members with it, about twice as fast as zlib; without it libzip (zlib) does.
pkg_check_modules(LIBDEFLATE IMPORTED_TARGET libdeflate)
if(LIBDEFLATE_FOUND)
  target_link_libraries(pfslam_io PRIVATE PkgConfig::LIBDEFLATE)
  target_compile_definitions(pfslam_io PRIVATE PFSLAM_HAVE_LIBDEFLATE)
endif()
