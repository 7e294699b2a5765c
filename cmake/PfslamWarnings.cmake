# pfslam_warnings: an INTERFACE target every project target links PRIVATE, so that
# warnings apply to our code only (never to Eigen/VTK/Qt headers, included as SYSTEM).
add_library(pfslam_warnings INTERFACE)
target_compile_options(pfslam_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic>)
