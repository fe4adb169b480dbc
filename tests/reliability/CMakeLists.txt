# Reliability: the invalid-input corpus through the CLI, determinism, scale, numerical health of
# the adaptive kernels, and the flagship step loop under a counting allocator.
set(_cli_helpers "${PROJECT_SOURCE_DIR}/tests/cli/cli_helpers.cpp")

superblock_add_test(test_invalid_corpus SOURCES test_invalid_corpus.cpp ${_cli_helpers}
  PLUGINS superblock superblock_std superblock_aero superblock_adaptive superblock_bad_fmu_corpus)
target_include_directories(test_invalid_corpus PRIVATE "${PROJECT_SOURCE_DIR}/tests/cli")
# The bad-FMU cases (tests/fmi/fmus): generated files, and what they need to run.
set(_has_fmu_block 0)
if(TARGET superblock_fmi_plugin)
  set(_has_fmu_block 1)
  add_dependencies(test_invalid_corpus superblock_fmi_plugin)
endif()
set(_has_fmu_info 0)
if(EXISTS "${PROJECT_SOURCE_DIR}/runner/cmd_fmu.cpp")
  set(_has_fmu_info 1)
endif()
target_compile_definitions(test_invalid_corpus PRIVATE
  SUPERBLOCK_GENERATED_INVALID_DIR="${SUPERBLOCK_GENERATED_INVALID_DIR}"
  SUPERBLOCK_HAS_FMU_BLOCK=${_has_fmu_block} SUPERBLOCK_HAS_FMU_INFO=${_has_fmu_info})

# Small hostile inputs through the CLI, each under a time and an address-space limit (issue 23).
superblock_add_test(test_hostile_sizes SOURCES test_hostile_sizes.cpp ${_cli_helpers}
  PLUGINS superblock superblock_std superblock_aero superblock_adaptive)
target_include_directories(test_hostile_sizes PRIVATE "${PROJECT_SOURCE_DIR}/tests/cli")

superblock_add_test(test_determinism SOURCES test_determinism.cpp ${_cli_helpers}
  LIBS Qt6::Core
  PLUGINS superblock superblock_std superblock_aero superblock_adaptive)
target_include_directories(test_determinism PRIVATE "${PROJECT_SOURCE_DIR}/tests/cli")

superblock_add_test(test_scale SOURCES test_scale.cpp
  PLUGINS superblock_std superblock_aero superblock_adaptive)

superblock_add_test(test_flagship_no_alloc
  SOURCES test_flagship_no_alloc.cpp ${SUPERBLOCK_TEST_SUPPORT}/alloc_counter.cpp
  PLUGINS superblock_std superblock_aero superblock_adaptive)

# 10^7 estimator steps of pure arithmetic (~15 s in Release, minutes under ASan): excluded from the
# asan test preset; the same kernels run under ASan in tests/adaptive.
superblock_add_test(test_numerical_health
  SOURCES test_estimator_health.cpp test_condition_bound.cpp
  LIBS superblock_adaptive_kernels
  PROPERTIES LABELS "slow_under_asan")

# Issue 23's shared-machine holes (outputs through planted links, folders of others, plugins from
# the working folder, files that are not files, DOT escaping, --resume of forged rows).
superblock_add_test(test_shared_machine SOURCES test_shared_machine.cpp ${_cli_helpers}
  PLUGINS superblock superblock_std)
target_include_directories(test_shared_machine PRIVATE "${PROJECT_SOURCE_DIR}/tests/cli")
