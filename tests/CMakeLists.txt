# Qt Test suites registered with CTest. pfslam_add_test(name SOURCES ... LIBS ...
# LABELS ... TIMEOUT s [GL]) builds one test executable; GL tests need an X server
# (scripts/test runs ctest under xvfb-run). Workbench windows save finished runs into
# PFSLAM_PROJECT_DIR (under the build folder), not into the user's data location.
add_library(pfslam_test_support STATIC support/test_data.cpp support/temp_dir.cpp
  support/room_log.cpp)
target_include_directories(pfslam_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pfslam_test_support PUBLIC pfslam_common Qt6::Test PRIVATE pfslam_warnings)

function(pfslam_add_test name)
  cmake_parse_arguments(T "GL" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE pfslam_test_support ${T_LIBS} pfslam_warnings)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  # Sanitizer trees (asan, tsan presets) run the same code 5-15 times slower (measured:
  # the demo simulation in test_loader_registry 8 s -> 120+ s under ASan at load 8).
  if(PFSLAM_SANITIZE OR PFSLAM_FUZZ OR PFSLAM_TSAN)
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 5")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "PFSLAM_BINARY_DIR=${PROJECT_BINARY_DIR};PFSLAM_SOURCE_DIR=${PROJECT_SOURCE_DIR};PFSLAM_PROJECT_DIR=${PROJECT_BINARY_DIR}/test-output/workbench-project")
endfunction()

add_subdirectory(core)
add_subdirectory(common)
add_subdirectory(geometry)
add_subdirectory(data)
add_subdirectory(io)
add_subdirectory(export)
add_subdirectory(sim)
add_subdirectory(texture)
add_subdirectory(motion)
add_subdirectory(mapping)
add_subdirectory(observation)
add_subdirectory(filter)
add_subdirectory(slam)
add_subdirectory(runs)
add_subdirectory(app)
add_subdirectory(sweep)
if(PFSLAM_BUILD_GUI)
  add_subdirectory(scene)
  # The workbench window as the GUI tests open it (support/workbench_window.h).
  add_library(pfslam_workbench_test_support STATIC support/workbench_window.cpp)
  target_link_libraries(pfslam_workbench_test_support PUBLIC pfslam_test_support pfslam_widgets
    PRIVATE pfslam_warnings)
  add_subdirectory(widgets)
endif()
