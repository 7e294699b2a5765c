# Texture mapping from RGB-D (Kinect) and stereo (KAIST) images onto the floor grid.
add_library(pfslam_texture STATIC
  texture_options.cpp
  texture_grid.cpp
  kinect_model.cpp
  stereo_processor.cpp
  image_loading.cpp
  texture_export.cpp
  texture_mapper.cpp
  texture_feed.cpp)
pfslam_target_headers(pfslam_texture)
target_link_libraries(pfslam_texture
  PUBLIC pfslam_data opencv_core
  PRIVATE opencv_imgproc opencv_calib3d opencv_imgcodecs nlohmann_json::nlohmann_json
          pfslam_warnings)
