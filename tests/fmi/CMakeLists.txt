# FMI: the test FMUs and the Reference FMUs first (fmus/: superblock_use_test_fmus,
# superblock_use_reference_fmus), then the tests.
add_subdirectory(fmus)

# The own test FMUs through a dlopen driver (no Superblock code under test: the FMI headers only).
superblock_add_test(test_testfmu SOURCES test_testfmu.cpp LIBS PkgConfig::SB_TEST_LIBZIP ${CMAKE_DL_LIBS})
superblock_use_test_fmus(test_testfmu)

# The model description reader, the archive and its cache (superblock_fmi); the archive tests
# write hostile zips with libzip directly.
superblock_add_test(test_fmi_core
  SOURCES test_model_description.cpp test_archive.cpp
  LIBS superblock_fmi PkgConfig::SB_TEST_LIBZIP)
superblock_use_test_fmus(test_fmi_core)
superblock_use_reference_fmus(test_fmi_core)

# superblock fmu info on the test FMU and (when present) a Reference FMU.
superblock_add_test(test_fmu_info SOURCES test_fmu_info.cpp PLUGINS superblock)
superblock_use_test_fmus(test_fmu_info)
superblock_use_reference_fmus(test_fmu_info)

# The test FMUs' model descriptions against their binaries (through openFmu), and the Reference
# FMUs as co-simulation against their <Model>_out.csv (skipped when ../shared/reference-fmus is absent).
superblock_add_test(test_testfmu_open SOURCES test_testfmu_open.cpp LIBS superblock_fmi ${CMAKE_DL_LIBS})
superblock_use_test_fmus(test_testfmu_open)
superblock_use_reference_fmus(test_testfmu_open)

# The FMU block (plugins/fmi).
include(fmu_block_tests.cmake)

# export-fmu: a co-simulation master linked with nothing of Superblock (run with an empty
# environment), and the tests that drive exported FMUs with it against `superblock run`.
add_executable(export_driver export_driver.cpp)
target_include_directories(export_driver PRIVATE "${PROJECT_SOURCE_DIR}/core/include")
target_link_libraries(export_driver PRIVATE ${CMAKE_DL_LIBS})
superblock_add_test(test_export SOURCES test_export.cpp "${PROJECT_SOURCE_DIR}/tests/cli/cli_helpers.cpp"
  LIBS superblock_fmi PLUGINS superblock superblock_std superblock_aero superblock_adaptive superblock_fmi_plugin export_driver superblock_fmu_loader superblock_fmu_runtime)
target_include_directories(test_export PRIVATE "${PROJECT_SOURCE_DIR}/tests/cli")
target_compile_definitions(test_export PRIVATE EXPORT_DRIVER="$<TARGET_FILE:export_driver>")
