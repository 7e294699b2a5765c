# Filled in as the slam component lands: list sources explicitly (no GLOB).
add_library(pfslam_slam INTERFACE)
target_include_directories(pfslam_slam INTERFACE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_slam INTERFACE pfslam_data)
