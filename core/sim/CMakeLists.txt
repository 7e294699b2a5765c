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
  demo_dataset.cpp
  turning_path.cpp
  ring_layout.cpp
  odometry_model.cpp
  laser_model.cpp
  scenario.cpp)
target_include_directories(pfslam_sim PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_sim
  PUBLIC pfslam_data pfslam_geometry pfslam_common opencv_core
  PRIVATE opencv_imgproc TBB::tbb pfslam_warnings)

# pfslam_sim_export: writes simulated datasets in the ECE276A folder format, stress
# scenarios as CARMEN logs with their ground-truth relations (eval/relations.h). A separate target because it needs pfslam_io (npz writer, TUM trajectories),
# which itself links pfslam_sim for openDataset("demo").
add_library(pfslam_sim_export STATIC
  ece276a_writer.cpp
  carmen_writer.cpp
  relations_sampler.cpp
  scenario_export.cpp)
target_include_directories(pfslam_sim_export PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_sim_export
  PUBLIC pfslam_sim pfslam_io pfslam_eval
  PRIVATE opencv_imgcodecs nlohmann_json::nlohmann_json pfslam_warnings)
