# Filled in as the io component lands: list sources explicitly (no GLOB).
add_library(pfslam_io INTERFACE)
target_include_directories(pfslam_io INTERFACE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_io INTERFACE pfslam_data)
