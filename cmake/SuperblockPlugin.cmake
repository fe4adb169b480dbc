# superblock_add_plugin(<target> METADATA <file.json> SOURCES <src>...)
# Builds a block plugin (a Qt plugin module) linked to Superblock::core. In the Superblock build it
# lands in the build's plugin folder; out of tree it lands in the caller's binary dir unless
# SUPERBLOCK_PLUGIN_OUTPUT_DIR is set.
function(superblock_add_plugin target)
  cmake_parse_arguments(ARG "" "METADATA" "SOURCES" ${ARGN})
  add_library(${target} MODULE ${ARG_SOURCES})
  # Installed plugins live in <libdir>/superblock/plugins and find libsuperblock two levels up.
  set_target_properties(${target} PROPERTIES AUTOMOC ON PREFIX "lib" INSTALL_RPATH "$ORIGIN/../..")
  if(ARG_METADATA)
    # moc embeds the metadata file; make edits to it rebuild the plugin.
    set_property(TARGET ${target} APPEND PROPERTY AUTOMOC_DEPEND_FILTERS "Q_PLUGIN_METADATA" "FILE \"([^\"]+)\"")
    target_sources(${target} PRIVATE ${ARG_METADATA})
  endif()
  if(TARGET superblock_core)
    target_link_libraries(${target} PRIVATE superblock_core)
  else()
    target_link_libraries(${target} PRIVATE Superblock::core)
  endif()
  target_link_libraries(${target} PRIVATE Qt6::Core)
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
  if(SUPERBLOCK_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${SUPERBLOCK_PLUGIN_OUTPUT_DIR}")
  endif()
endfunction()
