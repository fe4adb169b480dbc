superblock_add_test(test_analysis
  SOURCES test_linearize.cpp test_analyze.cpp test_root_locus.cpp
  LIBS superblock_analysis
  PLUGINS superblock superblock_std superblock_aero superblock_adaptive)
