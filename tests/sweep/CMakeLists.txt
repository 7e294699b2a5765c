# Test suites for the sweep library and `pfslam sweep` (label "sweep").
pfslam_add_test(test_sweep_spec SOURCES test_sweep_spec.cpp
  LIBS pfslam_sweep LABELS sweep TIMEOUT 60)
pfslam_add_test(test_sweep_local SOURCES test_sweep_local.cpp
  LIBS pfslam_sweep opencv_core opencv_imgcodecs LABELS sweep TIMEOUT 300)
add_dependencies(test_sweep_local pfslam)

# A real one-node Slurm cluster on localhost (slurm_cluster.sh; needs root, slurm-wlm and
# munge from scripts/setup-deps): a 6-run sweep as a job array equals the local sweep bit
# for bit; a task killed mid-run is finished by a re-submission without re-running others.
add_test(NAME test_sweep_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_slurm.sh
         ${PROJECT_BINARY_DIR}/app/pfslam ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(test_sweep_slurm PROPERTIES LABELS "sweep;slurm" TIMEOUT 600 RUN_SERIAL TRUE)
