# The standard block library, itself a plugin loaded through the same interface as users' plugins.
file(GLOB SUPERBLOCK_STD_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(SUPERBLOCK_STD_SOURCES)
  superblock_add_plugin(superblock_std METADATA std_blocks.json SOURCES ${SUPERBLOCK_STD_SOURCES})
  install(TARGETS superblock_std LIBRARY DESTINATION ${SUPERBLOCK_PLUGIN_INSTALL_DIR})
endif()
