# pfslam_sweep: parameter sweeps (spec, expansion, local pool, Slurm backend, collect,
# figures) over the `pfslam run` command. Above core, below widgets and app (the CLI's
# `pfslam sweep` verbs and the workbench's Sweeps panel are thin layers over it).
add_library(pfslam_sweep STATIC
  sweep_spec.cpp
  spec_sampling.cpp
  sweep_plan.cpp
  run_process.cpp
  dataset_caches.cpp
  sweep_workers.cpp
  local_runner.cpp
  slurm_backend.cpp
  sweep_results.cpp
  plot_canvas.cpp
  sweep_figures.cpp)
pfslam_target_headers(pfslam_sweep)
target_link_libraries(pfslam_sweep PUBLIC pfslam_slam nlohmann_json::nlohmann_json
  PRIVATE pfslam_common pfslam_io pfslam_datasets pfslam_sim opencv_core opencv_imgproc opencv_imgcodecs pfslam_warnings)
