# Benchmarks (issue 6): Google Benchmark programs, run by scripts/bench.sh; docs/performance.md.
find_package(benchmark REQUIRED)

# The hand-fused flagship loop, shared by the engine-overhead benchmark and tests/perf.
add_library(superblock_bench_fused STATIC fused/flagship_fused.cpp)
target_include_directories(superblock_bench_fused PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fused)
target_link_libraries(superblock_bench_fused PUBLIC superblock_adaptive_kernels Eigen3::Eigen
  nlohmann_json::nlohmann_json PRIVATE Boost::headers)

# Plugin loading (the test kit's registry), diagram paths and the generated chains.
add_library(superblock_bench_support STATIC support/bench_support.cpp)
target_include_directories(superblock_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(superblock_bench_support PUBLIC superblock_core PRIVATE superblock_testing)
target_compile_definitions(superblock_bench_support PRIVATE SUPERBLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")


function(superblock_add_bench name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE superblock_bench_support benchmark::benchmark)
  add_dependencies(${name} superblock_std superblock_aero superblock_adaptive)
endfunction()

superblock_add_bench(bench_engine_overhead engine_overhead.cpp)
target_link_libraries(bench_engine_overhead PRIVATE superblock_bench_fused)
target_include_directories(bench_engine_overhead PRIVATE "${PROJECT_SOURCE_DIR}/core")
superblock_add_bench(bench_realtime realtime.cpp)
superblock_add_bench(bench_growth growth.cpp)
superblock_add_bench(bench_estimator estimator.cpp)
target_link_libraries(bench_estimator PRIVATE superblock_adaptive_kernels)
add_executable(peer_check peers/peer_check.cpp)
target_link_libraries(peer_check PRIVATE superblock_core superblock_lti)

# The sweep benchmark runs the CLI (and mpirun, when installed) as subprocesses.
find_program(SUPERBLOCK_BENCH_MPIRUN NAMES mpirun mpiexec)
if(NOT SUPERBLOCK_BENCH_MPIRUN)
  set(SUPERBLOCK_BENCH_MPIRUN "")
endif()
add_executable(bench_sweep sweep.cpp)
target_link_libraries(bench_sweep PRIVATE benchmark::benchmark Qt6::Core)
add_dependencies(bench_sweep superblock ${_bench_plugins})
# MPI's own launch cost, measured beside the sweep (MPI_Init and MPI_Finalize, nothing else).
find_package(MPI COMPONENTS CXX QUIET)
set(SUPERBLOCK_BENCH_MPI_BARE "")
if(MPI_CXX_FOUND AND SUPERBLOCK_BENCH_MPIRUN)
  add_executable(bench_mpi_bare sweep/mpi_bare.cpp)
  target_link_libraries(bench_mpi_bare PRIVATE MPI::MPI_CXX)
  add_dependencies(bench_sweep bench_mpi_bare)
  set(SUPERBLOCK_BENCH_MPI_BARE "$<TARGET_FILE:bench_mpi_bare>")
endif()
target_compile_definitions(bench_sweep PRIVATE
  SUPERBLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SUPERBLOCK_CLI="$<TARGET_FILE:superblock>"
  SUPERBLOCK_MPIRUN="${SUPERBLOCK_BENCH_MPIRUN}"
  SUPERBLOCK_MPI_BARE="${SUPERBLOCK_BENCH_MPI_BARE}"
  SUPERBLOCK_BENCH_OUT="${PROJECT_BINARY_DIR}/bench-results")

# The thesis A/C exported as an FMU and imported back against the native closed loop (issue 18).
superblock_add_bench(bench_fmu_roundtrip fmu_roundtrip.cpp)
target_link_libraries(bench_fmu_roundtrip PRIVATE superblock_fmu_export)
target_include_directories(bench_fmu_roundtrip PRIVATE "${PROJECT_SOURCE_DIR}/core")
add_dependencies(bench_fmu_roundtrip superblock_fmi_plugin superblock_fmu_loader superblock_fmu_runtime)
