add_executable(pfslam-workbench main.cpp)
target_link_libraries(pfslam-workbench PRIVATE pfslam_widgets pfslam_resources pfslam_warnings)
install(TARGETS pfslam-workbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
