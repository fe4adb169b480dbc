# Chapter V / Appendix D claims of the thesis, as runs of the scenarios (in-process, with the test kit).
superblock_add_test(test_thesis
  SOURCES test_command_maneuver.cpp test_fixed_gain.cpp test_adaptive.cpp
          test_full_id.cpp test_appendix_d.cpp test_scenarios.cpp
  PLUGINS superblock_std superblock_aero superblock_adaptive)
