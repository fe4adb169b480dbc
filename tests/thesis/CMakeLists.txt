# Chapter V / Appendix D claims of the thesis, as runs of the scenarios through the CLI.
superblock_add_test(test_thesis
  SOURCES thesis_fixture.cpp test_command_maneuver.cpp test_fixed_gain.cpp test_adaptive.cpp
          test_full_id.cpp test_appendix_d.cpp test_scenarios.cpp
  PLUGINS superblock_std superblock_aero superblock_adaptive)
add_dependencies(test_thesis superblock)
