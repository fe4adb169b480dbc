superblock_add_test(test_cli SOURCES test_cli.cpp cli_helpers.cpp PLUGINS superblock superblock_std)
superblock_add_test(test_out_of_tree_plugin SOURCES test_out_of_tree_plugin.cpp cli_helpers.cpp
  PLUGINS superblock superblock_std PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
# The example is built with this build's compiler and linker flags: against a sanitized install
# (the asan preset) its test links the instrumented libsuperblock_testing.a, which needs them.
target_compile_definitions(test_out_of_tree_plugin PRIVATE CMAKE_COMMAND_PATH="${CMAKE_COMMAND}"
  OUT_OF_TREE_CXX_FLAGS="${CMAKE_CXX_FLAGS}" OUT_OF_TREE_EXE_LINKER_FLAGS="${CMAKE_EXE_LINKER_FLAGS}"
  OUT_OF_TREE_MODULE_LINKER_FLAGS="${CMAKE_MODULE_LINKER_FLAGS}")
