superblock_add_test(test_cli SOURCES test_cli.cpp cli_helpers.cpp PLUGINS superblock superblock_std)
superblock_add_test(test_out_of_tree_plugin SOURCES test_out_of_tree_plugin.cpp cli_helpers.cpp
  PLUGINS superblock superblock_std PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
target_compile_definitions(test_out_of_tree_plugin PRIVATE CMAKE_COMMAND_PATH="${CMAKE_COMMAND}")
