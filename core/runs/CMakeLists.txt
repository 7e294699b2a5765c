# pfslam_runs: the workbench's run history, Qt-free — one finished run as a record
# (parameters, seed, engines, trajectories, error series, scores; run_record), built
# from a RunSession (run_capture) and kept in a project folder as JSON + TUM files
# written atomically (run_store). Beside slam (it reads sessions and reports), below
# the widgets that show it.
add_library(pfslam_runs STATIC
  run_record.cpp
  run_capture.cpp
  run_store.cpp)
pfslam_target_headers(pfslam_runs)
target_link_libraries(pfslam_runs
  PUBLIC pfslam_geometry pfslam_eval nlohmann_json::nlohmann_json
  PRIVATE pfslam_slam pfslam_data pfslam_export pfslam_io pfslam_common pfslam_warnings)
