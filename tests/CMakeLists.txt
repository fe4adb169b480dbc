find_package(GTest REQUIRED)
include(GoogleTest)

# Helpers shared by several test areas (the heap-allocation counter, the thesis tables); every
# test links the test kit (superblock/testing.hpp, Superblock::testing).
set(SUPERBLOCK_TEST_SUPPORT "${CMAKE_CURRENT_SOURCE_DIR}/support")

# The tests' own code (set-up and assertions) is built at -O1 -g1 in the optimised configurations:
# half the compile time of -O2 -g, with line numbers in backtraces. The code under test (the core,
# the plugins, the CLI) is built as shipped. Sources of one executable are compiled in batches
# (unity build), so the templates they share are instantiated once per batch.
set(SUPERBLOCK_TEST_UNITY_BATCH 4 CACHE STRING "Test sources per unity batch (0: no unity build)")
function(superblock_test_flags target)
  target_compile_options(${target} PRIVATE "$<$<CONFIG:RelWithDebInfo,Release>:-O1;-g1>")
  if(SUPERBLOCK_TEST_UNITY_BATCH GREATER 0)
    superblock_unity(${target} ${SUPERBLOCK_TEST_UNITY_BATCH})
  endif()
endfunction()

# superblock_add_test(<name> SOURCES <src>... [LIBS <lib>...] [PLUGINS <target>...] [PROPERTIES <ctest props>...])
# One executable per test file group, so one broken area does not hide the others. Test
# executables land in the build's bin/ folder and find the build plugins like the CLI does.
function(superblock_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PLUGINS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE superblock_core superblock_testing GTest::gtest GTest::gtest_main ${ARG_LIBS})
  target_include_directories(${name} PRIVATE "${SUPERBLOCK_TEST_SUPPORT}")
  superblock_test_flags(${name})
  superblock_pch_reuse(${name} superblock_test_pch)
  target_compile_definitions(${name} PRIVATE
    SUPERBLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SUPERBLOCK_BINARY_DIR="${PROJECT_BINARY_DIR}"
    SUPERBLOCK_PLUGIN_DIR="${SUPERBLOCK_PLUGIN_OUTPUT_DIR}"
    SUPERBLOCK_CLI="$<TARGET_FILE:superblock>")
  if(ARG_PLUGINS)
    add_dependencies(${name} ${ARG_PLUGINS})
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY "${PROJECT_BINARY_DIR}" DISCOVERY_TIMEOUT 60
    PROPERTIES ${ARG_PROPERTIES})
endfunction()

# The test executables' one precompiled header (GoogleTest on top of the common ones).
# An executable like them, so its flags are theirs (-fPIE, not a library's -fPIC).
add_executable(superblock_test_pch "${CMAKE_CURRENT_SOURCE_DIR}/support/pch_anchor.cpp")
target_link_libraries(superblock_test_pch PRIVATE superblock_core superblock_testing GTest::gtest GTest::gtest_main)
superblock_test_flags(superblock_test_pch)
superblock_pch(superblock_test_pch <gtest/gtest.h>)

file(GLOB _areas LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(area IN LISTS _areas)
  if(IS_DIRECTORY "${area}" AND EXISTS "${area}/CMakeLists.txt")
    add_subdirectory("${area}")
  endif()
endforeach()
