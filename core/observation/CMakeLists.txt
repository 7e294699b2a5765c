# Filled in as the observation component lands: list sources explicitly (no GLOB).
add_library(pfslam_observation INTERFACE)
target_include_directories(pfslam_observation INTERFACE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_observation INTERFACE pfslam_data)
