# In-tree plugins. plugins/example is built out of tree against the install (see its README and the
# out_of_tree_plugin test), so it is not added here.
# WIP (SDK conversion): SUPERBLOCK_SKIP_PLUGINS lists plugin folders not yet converted.
set(SUPERBLOCK_SKIP_PLUGINS "" CACHE STRING "WIP: plugin folders to skip")
file(GLOB _plugins LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(p IN LISTS _plugins)
  get_filename_component(_name "${p}" NAME)
  if(IS_DIRECTORY "${p}" AND EXISTS "${p}/CMakeLists.txt" AND NOT _name STREQUAL "example" AND NOT _name IN_LIST SUPERBLOCK_SKIP_PLUGINS)
    add_subdirectory("${p}")
  endif()
endforeach()
