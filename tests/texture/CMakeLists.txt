# Test suites for texture/ are registered here with pfslam_add_test().
pfslam_add_test(test_stereo_depth SOURCES test_stereo_depth.cpp
  LIBS pfslam_texture pfslam_io opencv_imgproc opencv_imgcodecs
  LABELS core TIMEOUT 120)
pfslam_add_test(test_texture_formulas SOURCES test_texture_formulas.cpp
  LIBS pfslam_texture nlohmann_json::nlohmann_json opencv_imgcodecs LABELS core TIMEOUT 60)
pfslam_add_test(test_rgbd_texture SOURCES test_rgbd_texture.cpp
  LIBS pfslam_texture pfslam_sim LABELS core TIMEOUT 120)
pfslam_add_test(test_texture_engine SOURCES test_texture_engine.cpp
  LIBS pfslam_slam pfslam_sim LABELS core TIMEOUT 180)
