# Test suites for scene/ are registered here with pfslam_add_test().
# All of them render with OpenGL (GL): run under
#   xvfb-run -a -s "-screen 0 1920x1080x24" with LIBGL_ALWAYS_SOFTWARE=1.
add_library(pfslam_scene_fixtures STATIC scene_fixtures.cpp)
target_include_directories(pfslam_scene_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pfslam_scene_fixtures PUBLIC pfslam_scene PRIVATE pfslam_warnings)

pfslam_add_test(test_map_scene SOURCES test_map_scene.cpp
  LIBS pfslam_scene_fixtures Qt6::Test LABELS scene TIMEOUT 120 GL)
pfslam_add_test(test_figure_export SOURCES test_figure_export.cpp
  LIBS pfslam_scene_fixtures Qt6::Test opencv_imgcodecs LABELS scene TIMEOUT 120 GL)
pfslam_add_test(test_charts SOURCES test_charts.cpp
  LIBS pfslam_scene_fixtures Qt6::Test LABELS scene TIMEOUT 120 GL)
pfslam_add_test(test_figure_baselines SOURCES test_figure_baselines.cpp
  LIBS pfslam_scene_fixtures Qt6::Test opencv_imgcodecs opencv_imgproc LABELS scene TIMEOUT 120 GL)
pfslam_add_test(test_vtk_view_widget SOURCES test_vtk_view_widget.cpp
  LIBS pfslam_scene_fixtures pfslam_vtkview Qt6::Test Qt6::Widgets LABELS scene TIMEOUT 120 GL)
pfslam_add_test(test_map_figure SOURCES test_map_figure.cpp
  LIBS pfslam_scene_fixtures Qt6::Test LABELS scene TIMEOUT 120 GL)
