# pfslam_sim: the built-in simulator (procedural world, true path, sensors, ground
# truth) and the demo dataset.
add_library(pfslam_sim STATIC
  floor_pattern.cpp
  sim_layout.cpp
  sim_world.cpp
  sim_path.cpp
  sim_robot.cpp
  sim_sensors.cpp
  rgbd_renderer.cpp
  simulator.cpp
  demo_dataset.cpp)
target_include_directories(pfslam_sim PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_sim
  PUBLIC pfslam_data pfslam_geometry pfslam_common opencv_core
  PRIVATE opencv_imgproc TBB::tbb pfslam_warnings)
