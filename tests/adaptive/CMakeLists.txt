superblock_add_test(test_adaptive_lti SOURCES test_lti.cpp ${SUPERBLOCK_TEST_SUPPORT}/alloc_counter.cpp LIBS superblock_lti)
superblock_add_test(test_adaptive_kernels
  SOURCES test_hagglund.cpp test_conditioning.cpp test_porter_pi.cpp test_performance_index.cpp
          test_identifier.cpp ${SUPERBLOCK_TEST_SUPPORT}/alloc_counter.cpp
  LIBS superblock_adaptive_kernels)
superblock_add_test(test_adaptive_blocks
  SOURCES test_blocks.cpp ${SUPERBLOCK_TEST_SUPPORT}/alloc_counter.cpp
  LIBS superblock_adaptive_kernels
  PLUGINS superblock_std superblock_adaptive)
