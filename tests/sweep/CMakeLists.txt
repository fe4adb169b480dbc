# Batch runs (issue 5): sweep files, cases and seeds, results.csv invariance under threads and MPI
# ranks, resume, failed cases, MAT output, reports, the thesis studies in small. The sweep_* cases
# of the invalid corpus run with the whole corpus (tests/reliability).
find_package(PkgConfig REQUIRED)
pkg_check_modules(sweep_test_matio REQUIRED IMPORTED_TARGET matio)
find_program(SUPERBLOCK_MPIRUN NAMES mpirun mpiexec)

set(_cli_helpers "${PROJECT_SOURCE_DIR}/tests/cli/cli_helpers.cpp")
set(_defs
  SUPERBLOCK_MPIRUN="$<$<BOOL:${SUPERBLOCK_MPIRUN}>:${SUPERBLOCK_MPIRUN}>"
  SWEEP_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

superblock_add_test(test_sweep_cases SOURCES test_sweep_cases.cpp PLUGINS superblock_std)
superblock_add_test(test_sweep_dealer SOURCES test_sweep_dealer.cpp)

superblock_add_test(test_sweep_cli
  SOURCES test_sweep_cli.cpp sweep_helpers.cpp ${_cli_helpers}
  PLUGINS superblock superblock_std PROPERTIES TIMEOUT 600)
superblock_add_test(test_sweep_mat
  SOURCES test_sweep_mat.cpp sweep_helpers.cpp ${_cli_helpers}
  LIBS PkgConfig::sweep_test_matio PLUGINS superblock superblock_std)
superblock_add_test(test_sweep_report
  SOURCES test_sweep_report.cpp sweep_helpers.cpp ${_cli_helpers}
  PLUGINS superblock superblock_std PROPERTIES TIMEOUT 300)
superblock_add_test(test_sweep_studies
  SOURCES test_sweep_studies.cpp sweep_helpers.cpp ${_cli_helpers}
  PLUGINS superblock superblock_std superblock_aero superblock_adaptive PROPERTIES TIMEOUT 600)
# sweep --isolate and --case-timeout, with the blocks of tests/plugins that crash and hang on purpose.
superblock_add_test(test_sweep_isolate
  SOURCES test_sweep_isolate.cpp sweep_helpers.cpp ${_cli_helpers}
  PLUGINS superblock superblock_std fixture_misbehave PROPERTIES TIMEOUT 300)
target_compile_definitions(test_sweep_isolate PRIVATE FIXTURE_PLUGIN_ROOT="${PROJECT_BINARY_DIR}/test-plugins")
# The same with the test FMUs that crash, hang and allow one instance per process (tests/fmi/fmus).
if(TARGET superblock_fmi_plugin AND COMMAND superblock_use_test_fmus)
  superblock_add_test(test_sweep_isolate_fmu
    SOURCES test_sweep_isolate_fmu.cpp sweep_helpers.cpp ${_cli_helpers}
    PLUGINS superblock superblock_std superblock_fmi_plugin PROPERTIES TIMEOUT 300)
  superblock_use_test_fmus(test_sweep_isolate_fmu)
  list(APPEND _sweep_cli_tests test_sweep_isolate_fmu)
endif()
# A plugin of tests/plugins that fails to load, for the warning under mpirun.
add_dependencies(test_sweep_cli fixture_missing_type)
target_compile_definitions(test_sweep_cli PRIVATE FIXTURE_PLUGIN_ROOT="${PROJECT_BINARY_DIR}/test-plugins")
foreach(t test_sweep_cli test_sweep_isolate ${_sweep_cli_tests} test_sweep_mat test_sweep_report test_sweep_studies)
  target_include_directories(${t} PRIVATE "${PROJECT_SOURCE_DIR}/tests/cli")
  target_compile_definitions(${t} PRIVATE ${_defs})
endforeach()
target_compile_definitions(test_sweep_cases PRIVATE ${_defs})
