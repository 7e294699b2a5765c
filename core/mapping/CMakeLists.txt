# Filled in as the mapping component lands: list sources explicitly (no GLOB).
add_library(pfslam_mapping INTERFACE)
target_include_directories(pfslam_mapping INTERFACE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_mapping INTERFACE pfslam_data)
