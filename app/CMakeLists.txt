# pfslam_cli_lib: the CLI's subcommands as a library (thin main over it, testable).
add_library(pfslam_cli_lib STATIC
  cli/cli_app.cpp
  cli/info_command.cpp
  cli/run_command.cpp
  cli/run_figures_option.cpp
  cli/eval_command.cpp
  cli/sim_command.cpp
  cli/sweep_command.cpp)
target_include_directories(pfslam_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pfslam_cli_lib PUBLIC pfslam_core CLI11::CLI11
  PRIVATE pfslam_sim pfslam_sweep TBB::tbb opencv_imgcodecs pfslam_warnings)

# `pfslam run --figures` renders with the VTK scene library when the GUI is built.
if(PFSLAM_BUILD_GUI)
  target_link_libraries(pfslam_cli_lib PRIVATE pfslam_scene)
  target_compile_definitions(pfslam_cli_lib PRIVATE PFSLAM_WITH_SCENE=1)
endif()

add_executable(pfslam cli/main.cpp)
target_link_libraries(pfslam PRIVATE pfslam_cli_lib pfslam_warnings)
install(TARGETS pfslam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(PFSLAM_BUILD_GUI)
  add_subdirectory(gui)
endif()
