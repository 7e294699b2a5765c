add_library(pfslam_observation STATIC
  correlation_options.cpp
  correlation_matcher.cpp
  lattice_likelihood.cpp
  likelihood_field.cpp
  scan_refiner.cpp
  score_pyramid.cpp
  branch_bound_matcher.cpp
  shift_degeneracy.cpp)
pfslam_target_headers(pfslam_observation)
target_link_libraries(pfslam_observation
  PUBLIC pfslam_mapping nlohmann_json::nlohmann_json
  PRIVATE pfslam_warnings)
