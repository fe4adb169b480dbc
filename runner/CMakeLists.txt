add_executable(superblock main.cpp cli_common.cpp cmd_run.cpp cmd_check.cpp cmd_blocks.cpp
  cmd_linearize.cpp cmd_analyze.cpp cli_output.cpp cmd_schema.cpp cmd_draw.cpp cmd_fmt.cpp)
target_link_libraries(superblock PRIVATE superblock_core superblock_analysis Qt6::Core)
install(TARGETS superblock RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
