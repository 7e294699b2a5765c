# pfslam_sim: the built-in simulator (procedural world, true path, sensors, ground
# truth), the demo dataset and stress scenarios, registered as a loader (sim_loader),
# and the writers of simulated datasets: ECE276A folders, CARMEN logs with their
# ground-truth relations (eval/relations.h).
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
  scenario.cpp
  sim_loader.cpp
  ece276a_writer.cpp
  carmen_writer.cpp
  relations_sampler.cpp
  scenario_export.cpp)
pfslam_target_headers(pfslam_sim)
target_link_libraries(pfslam_sim
  PUBLIC pfslam_io pfslam_eval pfslam_data pfslam_geometry pfslam_common opencv_core
  PRIVATE pfslam_export opencv_imgproc opencv_imgcodecs TBB::tbb nlohmann_json::nlohmann_json
          pfslam_warnings)
