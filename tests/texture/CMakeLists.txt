# Test suites for texture/ are registered here with pfslam_add_test().
add_library(pfslam_texture_test_support STATIC kaist_calibration.cpp)
target_include_directories(pfslam_texture_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pfslam_texture_test_support PUBLIC pfslam_data PRIVATE pfslam_warnings)

pfslam_add_test(test_stereo_depth SOURCES test_stereo_depth.cpp
  LIBS pfslam_texture pfslam_texture_test_support opencv_imgproc opencv_imgcodecs
  LABELS core TIMEOUT 120)
pfslam_add_test(test_texture_formulas SOURCES test_texture_formulas.cpp
  LIBS pfslam_texture nlohmann_json::nlohmann_json opencv_imgcodecs LABELS core TIMEOUT 60)
pfslam_add_test(test_rgbd_texture SOURCES test_rgbd_texture.cpp
  LIBS pfslam_texture pfslam_sim LABELS core TIMEOUT 120)
pfslam_add_test(test_texture_engine SOURCES test_texture_engine.cpp
  LIBS pfslam_slam pfslam_sim LABELS core TIMEOUT 180)
