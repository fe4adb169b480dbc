superblock_add_test(engine_tests SOURCES
  test_wiring.cpp
  test_widths.cpp
  test_order.cpp
  test_sample_times.cpp
  test_simulate.cpp
  test_run_output.cpp
  test_loaded.cpp)
# Accelerator mode: compiles generated code with the system compiler; the build's plugins.
superblock_add_test(accelerate_tests SOURCES test_accelerate.cpp
  PLUGINS superblock_std superblock_aero superblock_adaptive)
target_include_directories(accelerate_tests PRIVATE "${PROJECT_SOURCE_DIR}/core")
# Replaces the global operator new to count allocations: its own executable.
superblock_add_test(engine_alloc_tests SOURCES test_no_alloc.cpp)
