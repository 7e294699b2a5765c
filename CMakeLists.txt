cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK CMake package needs it for its MPI target.
project(pfslam VERSION 0.1.0 DESCRIPTION "Particle-filter SLAM workbench for 2D LiDAR"
        HOMEPAGE_URL "https://example.invalid/pfslam" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PFSLAM_BUILD_GUI "Build the Qt/VTK workbench and scene library" ON)
option(PFSLAM_BUILD_TESTS "Build the test suites" ON)
option(PFSLAM_BUILD_BENCH "Build the Google Benchmark kernels" ON)
option(PFSLAM_FUZZ "Build libFuzzer targets (requires clang)" OFF)
option(PFSLAM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(PFSLAM_TSAN "Build with ThreadSanitizer" OFF)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PfslamWarnings)
include(PfslamTargetHeaders)

# ASan + UBSan (the `asan` preset: clang, tests and fuzz targets in one tree).
if(PFSLAM_SANITIZE OR PFSLAM_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# ThreadSanitizer (the `tsan` preset): the tests whose code crosses threads.
if(PFSLAM_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# Fuzzing: core/ is compiled with libFuzzer's coverage instrumentation as well
# (-fsanitize=fuzzer-no-link, core/CMakeLists.txt), fuzz/ links the libFuzzer driver
# into its targets. The tests of the same tree link those libraries without the driver:
# core is compiled once for the ASan suites and the fuzzers.
if(PFSLAM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PFSLAM_FUZZ needs clang (the asan preset sets it)")
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(BZip2 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)

if(PFSLAM_BUILD_GUI OR PFSLAM_BUILD_TESTS)
  find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets OpenGL Test)
endif()
if(PFSLAM_BUILD_GUI)
  find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonColor RenderingCore
               RenderingOpenGL2 RenderingAnnotation RenderingContext2D RenderingContextOpenGL2
               ChartsCore ViewsContext2D InteractionStyle InteractionWidgets RenderingFreeType
               RenderingGL2PSOpenGL2 IOExport IOExportGL2PS IOImage ImagingCore FiltersSources
               FiltersGeneral)
  set(CMAKE_AUTOMOC ON)
  set(CMAKE_AUTORCC ON)
endif()

add_subdirectory(core)
add_subdirectory(sweep)
if(PFSLAM_BUILD_GUI)
  add_subdirectory(widgets)
  # Unity builds (CMAKE_UNITY_BUILD, the sanitizer presets): slam_worker.cpp includes
  # TBB before any Qt header (TBB's profiling.h declares a member named `emit`, Qt's
  # keyword macro), so it stays a translation unit of its own.
  set_source_files_properties(widgets/workbench/slam_worker.cpp DIRECTORY widgets
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
add_subdirectory(app)
add_subdirectory(resources)

if(PFSLAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PFSLAM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PFSLAM_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(packaging)

# The link graph for the layer check (scripts/check_layers.py, test_layers).
include(PfslamLayerGraph)
pfslam_write_layer_graph()
