# Filled in as the texture component lands: list sources explicitly (no GLOB).
add_library(pfslam_texture INTERFACE)
target_include_directories(pfslam_texture INTERFACE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_texture INTERFACE pfslam_data)
