# pfslam_io: dataset loaders (one file each) + LoaderRegistry, npz/npy reader.
add_library(pfslam_io STATIC
  compressed_file.cpp
  load_options.cpp
  carmen_line_parser.cpp
  carmen_loader.cpp
  loader_registry.cpp)
target_include_directories(pfslam_io PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_io
  PUBLIC pfslam_data
  PRIVATE BZip2::BZip2 ZLIB::ZLIB pfslam_warnings)
