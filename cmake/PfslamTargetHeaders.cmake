# pfslam_target_headers(<target>): the target exposes only its own folder's headers.
# Headers are included as "<folder>/<file>.h" (core/filter/x.h as "filter/x.h"). Each
# target gets its own include root, build/include/<target>/, holding one symbolic link
# <folder> → the folder's sources, and that root is the target's PUBLIC include
# directory. So "filter/x.h" resolves only in targets that link pfslam_filter (directly
# or through a PUBLIC dependency), as DESIGN.md's layering says; a PRIVATE dependency's
# headers stay private. scripts/check_layers.py (test_layers) checks the layer order on
# top of this.
function(pfslam_target_headers target)
  get_filename_component(folder "${CMAKE_CURRENT_SOURCE_DIR}" NAME)
  set(root "${PROJECT_BINARY_DIR}/include/${target}")
  file(MAKE_DIRECTORY "${root}")
  if(NOT EXISTS "${root}/${folder}")
    file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}" "${root}/${folder}" SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC "${root}")
endfunction()
