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
