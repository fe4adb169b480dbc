# Broken plugins, each in its own folder so that a test can point --plugin-path at exactly one.
set(_fixture_root "${PROJECT_BINARY_DIR}/test-plugins")
set(_fixture_targets "")
# Hand-written Qt plugins (not superblock_add_plugin), so that their metadata can be wrong.
foreach(name wrong_api duplicate throws throws_other missing_type reserved_name)
  add_library(fixture_${name} MODULE fixtures/${name}.cpp fixtures/${name}.json)
  set_target_properties(fixture_${name} PROPERTIES AUTOMOC ON PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY "${_fixture_root}/${name}")
  target_link_libraries(fixture_${name} PRIVATE superblock_core Qt6::Core)
  list(APPEND _fixture_targets fixture_${name})
endforeach()
# A "shared library" that is not one.
file(MAKE_DIRECTORY "${_fixture_root}/corrupt")
file(WRITE "${_fixture_root}/corrupt/libcorrupt.so" "this is not an ELF file\n")

superblock_add_test(test_plugin_loading SOURCES test_plugin_loading.cpp ../cli/cli_helpers.cpp
  PLUGINS superblock superblock_std ${_fixture_targets})
target_include_directories(test_plugin_loading PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../cli")
target_compile_definitions(test_plugin_loading PRIVATE FIXTURE_PLUGIN_ROOT="${_fixture_root}")

# The test kit's declaration-consistency check over every plugin the build made, and the core's types.
set(_built_plugins "")
foreach(p std aero adaptive)
  if(TARGET superblock_${p})
    list(APPEND _built_plugins ${p})
  endif()
endforeach()
if(TARGET superblock_fmi_plugin)
  list(APPEND _built_plugins fmi)
endif()
list(JOIN _built_plugins "," _built_plugins)
superblock_add_test(test_consistency SOURCES test_consistency.cpp
  PLUGINS superblock_std superblock_aero superblock_adaptive superblock_fmi_plugin)
target_compile_definitions(test_consistency PRIVATE SUPERBLOCK_BUILT_PLUGINS="${_built_plugins}")
# The FMU block's example names the test FMU Lag.fmu (FMI 3), next to which it is taken to be written.
superblock_use_test_fmus(test_consistency)
