# The Reference FMUs of the Modelica Association (../shared/reference-fmus next to the source
# tree), built at build time for FMI 2 and FMI 3 into <build>/reference-fmus/fmi<2|3>/fmus/<Model>.fmu
# by their own CMake project. Their reference outputs stay in the source: <src>/<Model>/<Model>_out.csv.
# A test that uses them calls superblock_use_reference_fmus(<target>), which defines
#   SUPERBLOCK_REFERENCE_FMUS_SOURCE_DIR  the shared folder, "" when it is absent
#   SUPERBLOCK_REFERENCE_FMUS_FMI2_DIR    folder of the built FMI 2 .fmu files ("" when absent)
#   SUPERBLOCK_REFERENCE_FMUS_FMI3_DIR    the same for FMI 3
# and skips (GTEST_SKIP, see test_fmus.hpp) when they are "".
cmake_path(ABSOLUTE_PATH PROJECT_SOURCE_DIR NORMALIZE OUTPUT_VARIABLE _src)
cmake_path(APPEND _src ".." "shared" "reference-fmus" OUTPUT_VARIABLE _ref)
cmake_path(NORMAL_PATH _ref)
set(SUPERBLOCK_REFERENCE_FMUS_SOURCE_DIR "" CACHE INTERNAL "")
set(SUPERBLOCK_REFERENCE_FMUS_FMI2_DIR "" CACHE INTERNAL "")
set(SUPERBLOCK_REFERENCE_FMUS_FMI3_DIR "" CACHE INTERNAL "")

if(EXISTS "${_ref}/CMakeLists.txt")
  include(ExternalProject)
  set(_targets "")
  foreach(fmi 2 3)
    set(_models BouncingBall Dahlquist Feedthrough Stair VanDerPol)
    if(fmi EQUAL 3)
      list(APPEND _models Clocks Roberts)
    endif()
    set(_bin "${PROJECT_BINARY_DIR}/reference-fmus/fmi${fmi}")
    set(_products "")
    foreach(m IN LISTS _models)
      list(APPEND _products "${_bin}/fmus/${m}.fmu")
    endforeach()
    # Their sources are read-only and never change: configure and build once (no BUILD_ALWAYS).
    ExternalProject_Add(superblock_reference_fmus_fmi${fmi}
      SOURCE_DIR "${_ref}"
      BINARY_DIR "${_bin}"
      PREFIX "${PROJECT_BINARY_DIR}/reference-fmus/ep"
      STAMP_DIR "${PROJECT_BINARY_DIR}/reference-fmus/ep/stamp-fmi${fmi}"
      CMAKE_ARGS -DFMI_VERSION=${fmi} -DCMAKE_BUILD_TYPE=Release
                 -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
      BUILD_COMMAND ${CMAKE_COMMAND} --build "${_bin}" --parallel 2
      INSTALL_COMMAND ""
      BUILD_BYPRODUCTS ${_products}
      EXCLUDE_FROM_ALL ON
      LOG_CONFIGURE ON LOG_BUILD ON LOG_OUTPUT_ON_FAILURE ON)
    list(APPEND _targets superblock_reference_fmus_fmi${fmi})
    set(SUPERBLOCK_REFERENCE_FMUS_FMI${fmi}_DIR "${_bin}/fmus" CACHE INTERNAL "")
  endforeach()
  set(SUPERBLOCK_REFERENCE_FMUS_SOURCE_DIR "${_ref}" CACHE INTERNAL "")
  add_custom_target(superblock_reference_fmus DEPENDS ${_targets})
  message(STATUS "Reference FMUs: ${_ref} (built for the tests into ${PROJECT_BINARY_DIR}/reference-fmus)")
else()
  add_custom_target(superblock_reference_fmus)
  message(STATUS "Reference FMUs: ${_ref} is absent; the tests that need them will be skipped")
endif()

function(superblock_use_reference_fmus target)
  add_dependencies(${target} superblock_reference_fmus)
  target_compile_definitions(${target} PRIVATE
    SUPERBLOCK_REFERENCE_FMUS_SOURCE_DIR="${SUPERBLOCK_REFERENCE_FMUS_SOURCE_DIR}"
    SUPERBLOCK_REFERENCE_FMUS_FMI2_DIR="${SUPERBLOCK_REFERENCE_FMUS_FMI2_DIR}"
    SUPERBLOCK_REFERENCE_FMUS_FMI3_DIR="${SUPERBLOCK_REFERENCE_FMUS_FMI3_DIR}")
  target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/tests/fmi/fmus")
endfunction()
