# A minimal block plugin, built out of tree against an installed Superblock (README.md).
cmake_minimum_required(VERSION 3.25)
project(superblock_example_plugin VERSION 1.0.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Superblock 0.1 REQUIRED)
superblock_add_plugin(superblock_example NAME example DESCRIPTION "A minimal custom block: the first-order lag K/(tau s + 1)."
  SOURCES first_order_lag.cpp)
# Its test, with the test kit: -DSUPERBLOCK_EXAMPLE_TESTS=ON (or BUILD_TESTING=ON).
option(SUPERBLOCK_EXAMPLE_TESTS "Build the example plugin's test" OFF)
if(SUPERBLOCK_EXAMPLE_TESTS OR BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_executable(test_first_order_lag test_first_order_lag.cpp)
  target_link_libraries(test_first_order_lag PRIVATE Superblock::testing GTest::gtest_main)
  target_compile_definitions(test_first_order_lag PRIVATE EXAMPLE_PLUGIN="$<TARGET_FILE:superblock_example>")
  add_dependencies(test_first_order_lag superblock_example)
  add_test(NAME first_order_lag COMMAND test_first_order_lag)
endif()
