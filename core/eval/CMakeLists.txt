# Filled in as the eval component lands: list sources explicitly (no GLOB).
add_library(pfslam_eval INTERFACE)
target_include_directories(pfslam_eval INTERFACE ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(pfslam_eval INTERFACE pfslam_data)
