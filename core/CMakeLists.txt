# pfslam_core: no Qt, no VTK. One static library per folder, aggregated by the
# INTERFACE target pfslam_core that apps and tests link.
add_subdirectory(common)
add_subdirectory(geometry)
add_subdirectory(data)
add_subdirectory(io)
add_subdirectory(export)
add_subdirectory(eval)
add_subdirectory(sim)
add_subdirectory(datasets)
add_subdirectory(motion)
add_subdirectory(mapping)
add_subdirectory(observation)
add_subdirectory(filter)
add_subdirectory(texture)
add_subdirectory(slam)
add_subdirectory(runs)

add_library(pfslam_core INTERFACE)
target_link_libraries(pfslam_core INTERFACE
  pfslam_common pfslam_geometry pfslam_data pfslam_io pfslam_export pfslam_sim
  pfslam_datasets pfslam_motion
  pfslam_mapping pfslam_observation pfslam_filter pfslam_texture pfslam_eval pfslam_slam pfslam_runs)

# PFSLAM_FUZZ (the asan preset): libFuzzer's coverage instrumentation (edge counters and
# comparison tracing) on the code fuzz/ explores: the parsers (common, data, io, eval,
# datasets) and the option parser in slam. Not on the simulator, mapping, matching and
# engines: their loops would only make the same tree's ASan test suites slower.
if(PFSLAM_FUZZ)
  foreach(target pfslam_common pfslam_data pfslam_io pfslam_eval pfslam_datasets)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  set_source_files_properties(slam/slam_options.cpp slam/preset_migration.cpp DIRECTORY slam
                              PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()
