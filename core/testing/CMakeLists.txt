# The test kit for block plugins (superblock/testing.hpp): exported as Superblock::testing. It uses
# no test framework, so a plugin's tests may use any.
add_library(superblock_testing STATIC testing.cpp bench.cpp consistency.cpp)
add_library(Superblock::testing ALIAS superblock_testing)
set_target_properties(superblock_testing PROPERTIES EXPORT_NAME testing OUTPUT_NAME superblock_testing)
target_link_libraries(superblock_testing PUBLIC superblock_core PRIVATE ${CMAKE_DL_LIBS})
# Where the default plugin folder is, relative to the folder of libsuperblock (build and install trees alike).
file(RELATIVE_PATH _testing_plugin_reldir "/root/${CMAKE_INSTALL_LIBDIR}" "/root/${SUPERBLOCK_PLUGIN_INSTALL_DIR}")
target_compile_definitions(superblock_testing PRIVATE SUPERBLOCK_TESTING_PLUGIN_RELDIR="${_testing_plugin_reldir}")
superblock_install(superblock_testing DESTINATION ${CMAKE_INSTALL_LIBDIR} EXPORT SuperblockTargets)
