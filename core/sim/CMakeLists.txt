# Filled in as the sim component lands: list sources explicitly (no GLOB).
add_library(pfslam_sim INTERFACE)
target_include_directories(pfslam_sim INTERFACE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_sim INTERFACE pfslam_data)
