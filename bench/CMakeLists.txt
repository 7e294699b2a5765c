# Google Benchmark kernels (figures go into the closing notes, never into tests).
find_package(benchmark REQUIRED)

# Texture mapping: one Kinect frame into the grid, one KAIST stereo pair to floor cells.
add_executable(bench_texture bench_texture.cpp)
target_link_libraries(bench_texture PRIVATE pfslam_texture pfslam_io pfslam_sim opencv_imgcodecs
  benchmark::benchmark pfslam_warnings)

# SLAM kernels: laser-grid correlation (particle-beam evaluations/s), ray casting.
add_executable(bench_slam bench_slam.cpp)
target_link_libraries(bench_slam PRIVATE pfslam_observation benchmark::benchmark pfslam_warnings)

# Loaders: CARMEN log load wall time, npz reader throughput (MB/s).
add_executable(bench_loaders bench_loaders.cpp)
target_link_libraries(bench_loaders PRIVATE pfslam_datasets PkgConfig::LIBZIP benchmark::benchmark
  pfslam_warnings)

# Simulator: world generation, path, LiDAR scans/s, one RGB-D frame, the demo dataset.
add_executable(bench_sim bench_sim.cpp)
target_link_libraries(bench_sim PRIVATE pfslam_sim benchmark::benchmark pfslam_warnings)

# Map view repaint: MapScene update + offscreen render, 1000 × 1000 grid, 100 particles
# (fps counter). GUI builds only; run under xvfb-run.
if(PFSLAM_BUILD_GUI)
  add_executable(bench_scene bench_scene.cpp)
  target_link_libraries(bench_scene PRIVATE pfslam_scene benchmark::benchmark pfslam_warnings)
endif()

# rbpf kernels: tiled copy-on-write map integration, scan refinement, improved proposal.
add_executable(bench_rbpf bench_rbpf.cpp)
target_link_libraries(bench_rbpf PRIVATE pfslam_slam benchmark::benchmark pfslam_warnings)

# Wide-window branch-and-bound scan matcher: score raster, max-pyramid, search, brute force.
add_executable(bench_wide_matcher bench_wide_matcher.cpp)
target_link_libraries(bench_wide_matcher PRIVATE pfslam_observation benchmark::benchmark
  pfslam_warnings)
target_include_directories(bench_wide_matcher PRIVATE ${PROJECT_SOURCE_DIR}/tests/slam)
