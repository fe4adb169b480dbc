# The project's own test FMUs, written in C against core/include/superblock/fmi/fmi{2,3}.h and
# packed into .fmu archives at build time, for FMI 2 and FMI 3 (model exchange and co-simulation
# in one FMU each):
#   Lag       the first-order lag of lag_model.h (analytic solutions)
#   LagCrash  Lag that raises SIGSEGV once the time reaches its parameter trip_time
#   LagHang   Lag that sleeps forever once the time reaches trip_time
#   LagOnce   Lag with canBeInstantiatedOnlyOncePerProcess="true" (refuses a second live instance)
#   LagArray  (FMI 3 only) Lag with an array input v[3] and an array output kv = k * v
# into ${SUPERBLOCK_TEST_FMU_DIR}/fmi<2|3>/<Name>.fmu. A test that uses them calls
# superblock_use_test_fmus(<target>): it builds them first and defines SUPERBLOCK_TEST_FMU_DIR.
# The Reference FMUs: reference_fmus.cmake (superblock_use_reference_fmus). The bad-FMU corpus
# (bad_fmus.cpp) is made from Lag.
enable_language(C)

set(SUPERBLOCK_TEST_FMU_DIR "${CMAKE_CURRENT_BINARY_DIR}" CACHE INTERNAL "The built test FMUs: fmi<2|3>/<Name>.fmu")
set(SUPERBLOCK_TEST_FMU_NAMES Lag LagCrash LagHang LagOnce CACHE INTERNAL "The test FMUs of FMI 2 and 3")

find_package(PkgConfig REQUIRED)
pkg_check_modules(SB_TEST_LIBZIP REQUIRED IMPORTED_TARGET GLOBAL libzip)
add_executable(superblock_pack_fmu pack_fmu.cpp)
target_link_libraries(superblock_pack_fmu PRIVATE PkgConfig::SB_TEST_LIBZIP)

set(_fmu_files "")
foreach(fmi 2 3)
  if(fmi EQUAL 2)
    set(_platform linux64)
  else()
    set(_platform x86_64-linux)
  endif()
  set(_models ${SUPERBLOCK_TEST_FMU_NAMES})
  if(fmi EQUAL 3)
    list(APPEND _models LagArray)
  endif()
  foreach(model IN LISTS _models)
    set(_stage "${CMAKE_CURRENT_BINARY_DIR}/stage/fmi${fmi}/${model}")
    set(_fmu "${CMAKE_CURRENT_BINARY_DIR}/fmi${fmi}/${model}.fmu")
    set(_target superblock_testfmu_fmi${fmi}_${model})
    string(UUID LAG_TOKEN NAMESPACE 6ba7b811-9dad-11d1-80b4-00c04fd430c8
           NAME "superblock-test-fmu-fmi${fmi}-${model}" TYPE SHA1 UPPER)
    set(LAG_TOKEN "{${LAG_TOKEN}}")
    set(LAG_MODEL ${model})
    set(LAG_ONCE false)
    set(LAG_FMI2_EXTRA "")
    set(LAG_FMI3_EXTRA "")
    set(LAG_FMI3_EXTRA_OUTPUTS "")
    set(LAG_FMI3_EXTRA_INITIAL "")
    set(_defines LAG_TOKEN="${LAG_TOKEN}")
    if(model STREQUAL "Lag")
      set(LAG_DESCRIPTION "First-order lag x' = (u - x)/tau with a feedthrough output, a state event and a time event")
    elseif(model STREQUAL "LagArray")
      set(LAG_DESCRIPTION "Lag with an array input v and an array output kv = k v")
      list(APPEND _defines LAG_ARRAY)
      set(LAG_FMI3_EXTRA "    <Float64 name=\"v\" valueReference=\"17\" causality=\"input\" variability=\"continuous\" start=\"1 2 3\" description=\"An array input\"><Dimension start=\"3\"/></Float64>\n    <Float64 name=\"kv\" valueReference=\"18\" causality=\"output\" variability=\"continuous\" initial=\"calculated\" description=\"k v\"><Dimension start=\"3\"/></Float64>\n")
      set(LAG_FMI3_EXTRA_OUTPUTS "    <Output valueReference=\"18\" dependencies=\"17\"/>\n")
      set(LAG_FMI3_EXTRA_INITIAL "    <InitialUnknown valueReference=\"18\" dependencies=\"11 17\"/>\n")
    elseif(model STREQUAL "LagOnce")
      set(LAG_DESCRIPTION "Lag that can be instantiated only once per process")
      set(LAG_ONCE true)
      list(APPEND _defines LAG_ONCE)
    else()
      if(model STREQUAL "LagCrash")
        set(LAG_DESCRIPTION "Lag that crashes (SIGSEGV) once the time reaches trip_time")
        list(APPEND _defines LAG_CRASH)
      else()
        set(LAG_DESCRIPTION "Lag that hangs (sleeps forever) once the time reaches trip_time")
        list(APPEND _defines LAG_HANG)
      endif()
      set(LAG_FMI2_EXTRA "    <!-- 16 --><ScalarVariable name=\"trip_time\" valueReference=\"16\" causality=\"parameter\" variability=\"fixed\" initial=\"exact\" description=\"Time of the trip\"><Real unit=\"s\" start=\"1\"/></ScalarVariable>\n")
      set(LAG_FMI3_EXTRA "    <Float64 name=\"trip_time\" valueReference=\"16\" causality=\"parameter\" variability=\"fixed\" start=\"1\" unit=\"s\" description=\"Time of the trip\"/>\n")
    endif()
    configure_file(fmi${fmi}.xml.in "${_stage}/modelDescription.xml" @ONLY)

    add_library(${_target} MODULE lag_fmi${fmi}.c lag_model.c)
    set_target_properties(${_target} PROPERTIES
      PREFIX "" OUTPUT_NAME ${model} C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
      C_VISIBILITY_PRESET hidden
      LIBRARY_OUTPUT_DIRECTORY "${_stage}/binaries/${_platform}")
    target_include_directories(${_target} PRIVATE "${PROJECT_SOURCE_DIR}/core/include" "${CMAKE_CURRENT_SOURCE_DIR}")
    # _POSIX_C_SOURCE: sleep() and raise() under -std=c11.
    target_compile_definitions(${_target} PRIVATE ${_defines} _POSIX_C_SOURCE=200809L)
    target_compile_options(${_target} PRIVATE -Wall -Wextra -Wpedantic)
    target_link_libraries(${_target} PRIVATE m)
    # Only the fmi* functions are exported; the link fails on a missing definition.
    target_link_options(${_target} PRIVATE "LINKER:--no-undefined")

    # libzip with a fixed time stamp (pack_fmu.cpp): the same files give the same archive bytes.
    add_custom_command(OUTPUT "${_fmu}"
      COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/fmi${fmi}"
      COMMAND superblock_pack_fmu "${_fmu}" "${_stage}" modelDescription.xml "binaries/${_platform}/${model}.so"
      DEPENDS superblock_pack_fmu ${_target} "${_stage}/modelDescription.xml"
      COMMENT "Packing test FMU fmi${fmi}/${model}.fmu"
      VERBATIM)
    list(APPEND _fmu_files "${_fmu}")
  endforeach()
endforeach()
add_custom_target(superblock_test_fmus ALL DEPENDS ${_fmu_files})

# The bad-FMU cases of the invalid corpus, generated into SUPERBLOCK_GENERATED_INVALID_DIR next
# to their diagrams; their .expect files are in tests/data/invalid (fmu_*.expect).
set(SUPERBLOCK_GENERATED_INVALID_DIR "${PROJECT_BINARY_DIR}/tests/data/invalid" CACHE INTERNAL
    "Generated cases of the invalid-input corpus")
add_executable(superblock_bad_fmus bad_fmus.cpp)
target_link_libraries(superblock_bad_fmus PRIVATE PkgConfig::SB_TEST_LIBZIP)
set(_bad "${SUPERBLOCK_GENERATED_INVALID_DIR}")
set(_bad_files "")
foreach(c corrupt_zip zip_slip missing_binary malformed_xml)
  list(APPEND _bad_files "${_bad}/fmus/${c}.fmu" "${_bad}/fmu_${c}.json")
endforeach()
list(APPEND _bad_files "${_bad}/fmus/Lag.fmu" "${_bad}/fmu_missing_variable.json")
add_custom_command(OUTPUT ${_bad_files}
  COMMAND superblock_bad_fmus "${CMAKE_CURRENT_BINARY_DIR}/fmi3/Lag.fmu" "${CMAKE_CURRENT_BINARY_DIR}/fmi2/Lag.fmu" "${_bad}"
  DEPENDS superblock_bad_fmus "${CMAKE_CURRENT_BINARY_DIR}/fmi3/Lag.fmu" "${CMAKE_CURRENT_BINARY_DIR}/fmi2/Lag.fmu"
  COMMENT "Writing the bad-FMU corpus cases"
  VERBATIM)
add_custom_target(superblock_bad_fmu_corpus ALL DEPENDS ${_bad_files})

function(superblock_use_test_fmus target)
  add_dependencies(${target} superblock_test_fmus)
  target_compile_definitions(${target} PRIVATE SUPERBLOCK_TEST_FMU_DIR="${SUPERBLOCK_TEST_FMU_DIR}")
  target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/tests/fmi/fmus")
endfunction()

include("${CMAKE_CURRENT_SOURCE_DIR}/reference_fmus.cmake")
