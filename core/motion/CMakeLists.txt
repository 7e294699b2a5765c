# Filled in as the motion component lands: list sources explicitly (no GLOB).
add_library(pfslam_motion INTERFACE)
target_include_directories(pfslam_motion INTERFACE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_motion INTERFACE pfslam_data)
