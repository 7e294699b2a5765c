# Filled in as the filter component lands: list sources explicitly (no GLOB).
add_library(pfslam_filter INTERFACE)
target_include_directories(pfslam_filter INTERFACE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_filter INTERFACE pfslam_data)
