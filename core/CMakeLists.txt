# One library, its sources in a folder per stage: the plugin SDK (sdk/), the registry and plugin
# loader (registry/), then file -> load/ -> compile/ -> simulate/ (accelerate/) -> output/, with
# sweep/ and authoring/ on top (docs/architecture.md); cache/ is the rule of every cache folder.
set(SUPERBLOCK_CORE_STAGES sdk registry load compile simulate cache accelerate output sweep authoring)
set(SUPERBLOCK_CORE_SOURCES "")
foreach(stage IN LISTS SUPERBLOCK_CORE_STAGES)
  file(GLOB _stage_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cpp")
  list(APPEND SUPERBLOCK_CORE_SOURCES ${_stage_sources})
  # A stage compiles as one translation unit (unity build by group) when SUPERBLOCK_UNITY is on:
  # its files share their templates' instantiations; the stages still build in parallel.
  set_source_files_properties(${_stage_sources} PROPERTIES UNITY_GROUP ${stage})
endforeach()
add_library(superblock_core SHARED ${SUPERBLOCK_CORE_SOURCES})
if(SUPERBLOCK_UNITY)
  set_target_properties(superblock_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
endif()
add_library(Superblock::core ALIAS superblock_core)
set_target_properties(superblock_core PROPERTIES OUTPUT_NAME superblock EXPORT_NAME core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
configure_file(include/superblock/sdk/api.hpp.in "${PROJECT_BINARY_DIR}/include/superblock/sdk/api.hpp" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/include/superblock/sdk/api.hpp" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/superblock/sdk)
target_include_directories(superblock_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The stages include each other's private headers by folder: "compile/compile_internal.hpp".
target_include_directories(superblock_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(superblock_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Qt6::Core
  PRIVATE Boost::headers muparser::muparser
          SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunlinsolband_shared SUNDIALS::sunmatrixdense_shared SUNDIALS::sunmatrixband_shared
          SUNDIALS::sunnonlinsolfixedpoint_shared)
target_link_libraries(superblock_core PRIVATE ${CMAKE_DL_LIBS})
superblock_pch(superblock_core)
# Calls inside the library go direct, not through the PLT (GCC's default allows interposing
# every exported function; clang's does not).
target_compile_options(superblock_core PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
target_compile_definitions(superblock_core PRIVATE
  SUPERBLOCK_PLUGIN_RELDIR="${SUPERBLOCK_PLUGIN_RELDIR}"
  SUPERBLOCK_CXX_COMPILER="${CMAKE_CXX_COMPILER}")
superblock_install(superblock_core DESTINATION ${CMAKE_INSTALL_LIBDIR} EXPORT SuperblockTargets)
install(DIRECTORY include/superblock DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN "*.in" EXCLUDE)

# MAT-file output (--format mat) through Debian's libmatio, in a module the core loads on first
# use (output/signal_mat_module.cpp): lib/superblock/libsuperblock_mat.so, in the build and install trees.
find_package(PkgConfig REQUIRED)
pkg_check_modules(matio REQUIRED IMPORTED_TARGET matio)
add_library(superblock_mat MODULE output/mat/signal_mat.cpp)
target_link_libraries(superblock_mat PRIVATE superblock_core PkgConfig::matio)
set_target_properties(superblock_mat PROPERTIES PREFIX "lib" OUTPUT_NAME superblock_mat
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/superblock"
  INSTALL_RPATH "$ORIGIN/..")
superblock_install(superblock_mat DESTINATION ${CMAKE_INSTALL_LIBDIR}/superblock)

# The test kit for plugin authors (superblock/testing.hpp), installed as Superblock::testing.
add_subdirectory(testing)

# The analysis tools (linearize, analyze): a separate library on top of the core.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/analysis/CMakeLists.txt")
  add_subdirectory(analysis)
endif()

# FMI: the model description reader and the FMU archive (libzip), a library of its own.
add_subdirectory(fmi)
