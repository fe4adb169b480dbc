# Build speed for the Superblock build (not installed). Precompiled headers: Eigen, nlohmann-json,
# Qt's core string types, GoogleTest and the standard headers are parsed once per target instead of
# once per translation unit, since nearly every source reaches them through the SDK headers.
# docs/performance.md has the measured effect. -DSUPERBLOCK_PCH=OFF builds without them (to check
# that every file includes what it uses).
option(SUPERBLOCK_PCH "Precompile the third-party and standard headers" ON)

set(SUPERBLOCK_PCH_HEADERS
  <algorithm> <cmath> <cstdint> <filesystem> <fstream> <functional> <map> <memory> <optional>
  <set> <sstream> <stdexcept> <string> <vector>
  <Eigen/Dense> <nlohmann/json.hpp>)

# superblock_pch(<target> [<header>...]): the target precompiles the common headers and these.
function(superblock_pch target)
  if(SUPERBLOCK_PCH)
    target_precompile_headers(${target} PRIVATE ${SUPERBLOCK_PCH_HEADERS} ${ARGN})
  endif()
endfunction()

# superblock_pch_reuse(<target> <from>): the target uses <from>'s precompiled header (same flags:
# the test executables share one).
function(superblock_pch_reuse target from)
  if(SUPERBLOCK_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
  endif()
endfunction()

# Unity builds: the core's stages each compile as one translation unit; the plugins, the CLI and the
# test executables in batches (superblock_unity, tests/CMakeLists.txt). -DSUPERBLOCK_UNITY=OFF
# compiles every file alone (to check that each includes what it uses and that no two files of a
# target define the same internal name).
option(SUPERBLOCK_UNITY "Unity builds of the core's stages, the plugins, the CLI and the tests" ON)

# superblock_unity(<target> [<batch size>]): the target's sources compile in unity batches (default 8).
function(superblock_unity target)
  set(batch 8)
  if(ARGC GREATER 1)
    set(batch ${ARGV1})
  endif()
  if(SUPERBLOCK_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${batch})
  endif()
endfunction()
