# In-tree plugins. plugins/example is built out of tree against the install (see its README and the
# out_of_tree_plugin test), so it is not added here.
file(GLOB _plugins LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(p IN LISTS _plugins)
  get_filename_component(_name "${p}" NAME)
  if(IS_DIRECTORY "${p}" AND EXISTS "${p}/CMakeLists.txt" AND NOT _name STREQUAL "example")
    add_subdirectory("${p}")
  endif()
endforeach()
