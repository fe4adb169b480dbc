# The FMU block (plugins/fmi): on the project's own test FMUs (tests/fmi/fmus, every build), and on
# the Reference FMUs when ../shared/reference-fmus is present (skipped, saying so, otherwise).
# Included from tests/fmi/CMakeLists.txt.
superblock_add_test(test_fmu_block
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_fmu_block.cpp ${SUPERBLOCK_TEST_SUPPORT}/alloc_counter.cpp
  LIBS superblock_analysis
  PLUGINS superblock_std superblock_fmi_plugin)
superblock_use_test_fmus(test_fmu_block)
superblock_add_test(test_fmu_block_reference
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_fmu_block_reference.cpp
  PLUGINS superblock_std superblock_fmi_plugin)
superblock_use_reference_fmus(test_fmu_block_reference)
