cmake_minimum_required(VERSION 3.25)
project(Superblock VERSION 0.1.0 DESCRIPTION "Plugin-based block-diagram simulation" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SUPERBLOCK_BUILD_TESTS "Build the test suite" ON)
option(SUPERBLOCK_BUILD_BENCH "Build the benchmarks" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Qt6 REQUIRED COMPONENTS Core)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(muparser REQUIRED)
# CVODE (cvode_bdf, cvode_adams), Debian's libsundials-dev.
find_package(SUNDIALS 6 REQUIRED)

# The build tree mirrors the install tree, so the binary finds its plugins the same way in both.
set(SUPERBLOCK_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/superblock/plugins")
file(RELATIVE_PATH SUPERBLOCK_PLUGIN_RELDIR "/root/${CMAKE_INSTALL_BINDIR}" "/root/${SUPERBLOCK_PLUGIN_INSTALL_DIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(SUPERBLOCK_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${SUPERBLOCK_PLUGIN_INSTALL_DIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# The plugin API version (the metadata's "api", SUPERBLOCK_PLUGIN_IID): bump it on any
# binary-incompatible change to the SDK (core/include/superblock/sdk).
set(SUPERBLOCK_PLUGIN_API 3)
include(cmake/SuperblockPlugin.cmake)
include(cmake/SuperblockFastBuild.cmake)
include(cmake/SuperblockInstall.cmake)

add_subdirectory(core)
add_subdirectory(blocks)
add_subdirectory(plugins)
add_subdirectory(runner)

# What running a diagram needs, and nothing else (quickstart.sh run builds this target): the CLI,
# the MAT-file module and every in-tree plugin.
get_property(_superblock_plugins GLOBAL PROPERTY SUPERBLOCK_PLUGIN_TARGETS)
add_custom_target(superblock_runtime DEPENDS superblock superblock_mat ${_superblock_plugins})

if(SUPERBLOCK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SUPERBLOCK_BUILD_BENCH AND EXISTS "${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()

# ---- package config for out-of-tree plugins: find_package(Superblock) ----
install(EXPORT SuperblockTargets NAMESPACE Superblock:: DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Superblock")
configure_package_config_file(cmake/SuperblockConfig.cmake.in
  "${PROJECT_BINARY_DIR}/SuperblockConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Superblock"
  PATH_VARS SUPERBLOCK_PLUGIN_INSTALL_DIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/SuperblockConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/SuperblockConfig.cmake"
              "${PROJECT_BINARY_DIR}/SuperblockConfigVersion.cmake"
              cmake/SuperblockPlugin.cmake
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Superblock")
