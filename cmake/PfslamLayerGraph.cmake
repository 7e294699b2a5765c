# Writes ${CMAKE_BINARY_DIR}/layer_graph.json: every target the project defines, with
# its source folder, sources and direct links (LINK_LIBRARIES = PUBLIC + PRIVATE,
# INTERFACE_LINK_LIBRARIES = what it passes on). scripts/check_layers.py reads it to
# check every quoted #include against the link graph and the layer order (DESIGN.md).

function(pfslam_collect_targets dir out_var)
  get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    pfslam_collect_targets("${sub}" sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out_var} ${targets} PARENT_SCOPE)
endfunction()

# A JSON array of the strings in `items` (generator expressions kept as written: the
# script unwraps $<LINK_ONLY:...> itself).
function(pfslam_json_array out_var)
  set(json "")
  foreach(item IN LISTS ARGN)
    string(REPLACE "\\" "\\\\" item "${item}")
    string(REPLACE "\"" "\\\"" item "${item}")
    string(APPEND json "\"${item}\",")
  endforeach()
  string(REGEX REPLACE ",$" "" json "${json}")
  set(${out_var} "[${json}]" PARENT_SCOPE)
endfunction()

function(pfslam_write_layer_graph)
  pfslam_collect_targets("${PROJECT_SOURCE_DIR}" all_targets)
  set(entries "")
  foreach(t IN LISTS all_targets)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "UTILITY" OR t MATCHES "_autogen")
      continue()
    endif()
    get_target_property(src_dir ${t} SOURCE_DIR)
    set(sources "")
    set(links "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(sources ${t} SOURCES)
      get_target_property(links ${t} LINK_LIBRARIES)
    endif()
    get_target_property(iface ${t} INTERFACE_LINK_LIBRARIES)
    foreach(var sources links iface)
      if(NOT ${var})
        set(${var} "")
      endif()
    endforeach()
    pfslam_json_array(j_sources ${sources})
    pfslam_json_array(j_links ${links})
    pfslam_json_array(j_iface ${iface})
    string(APPEND entries "\"${t}\":{\"type\":\"${type}\",\"dir\":\"${src_dir}\","
           "\"sources\":${j_sources},\"links\":${j_links},\"interface\":${j_iface}},\n")
  endforeach()
  string(REGEX REPLACE ",\n$" "\n" entries "${entries}")
  file(WRITE "${CMAKE_BINARY_DIR}/layer_graph.json"
       "{\"root\":\"${PROJECT_SOURCE_DIR}\",\"targets\":{\n${entries}}}\n")
endfunction()
