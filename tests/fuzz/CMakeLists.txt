# libFuzzer targets (clang only): configure with -DSUPERBLOCK_FUZZ=ON and
# CMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined so that the engine and the plugins
# are instrumented too; scripts/fuzz.sh does all of it in build-fuzz.
option(SUPERBLOCK_FUZZ "Build the libFuzzer targets (clang only)" OFF)

# The sweep harness in every build: its seeds and the hostile inputs of issue 23, replayed.
superblock_add_test(test_fuzz_replay SOURCES test_fuzz_replay.cpp fuzz_sweep.cpp
  PLUGINS superblock_std superblock_aero superblock_adaptive)

if(NOT SUPERBLOCK_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SUPERBLOCK_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
endif()

foreach(target fuzz_diagram fuzz_table fuzz_sweep)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE superblock_core superblock_testing)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE
    SUPERBLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${target} superblock_std superblock_aero superblock_adaptive)
endforeach()

# The FMU model description reader (core/fmi).
add_executable(fuzz_model_description fuzz_model_description.cpp)
target_link_libraries(fuzz_model_description PRIVATE superblock_fmi)
target_compile_options(fuzz_model_description PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_model_description PRIVATE -fsanitize=fuzzer)
