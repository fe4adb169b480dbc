# The hand-fused flagship loop of the benchmarks (bench/fused) against the engine.
if(SUPERBLOCK_BUILD_BENCH)
  superblock_add_test(test_perf
    SOURCES test_fused_matches_engine.cpp test_fast_paths.cpp
    LIBS superblock_bench_fused
    PLUGINS superblock_std superblock_aero superblock_adaptive)
endif()
if(TARGET test_perf)
  target_include_directories(test_perf PRIVATE "${PROJECT_SOURCE_DIR}/core")
endif()
