superblock_add_test(engine_tests SOURCES
  test_wiring.cpp
  test_widths.cpp
  test_order.cpp
  test_sample_times.cpp
  test_simulate.cpp
  test_run_output.cpp
  test_loaded.cpp)
# Replaces the global operator new to count allocations: its own executable.
superblock_add_test(engine_alloc_tests SOURCES test_no_alloc.cpp)
