add_executable(superblock main.cpp cli_common.cpp cmd_run.cpp cmd_check.cpp cmd_blocks.cpp
  cmd_linearize.cpp cmd_analyze.cpp cmd_sweep.cpp cmd_report.cpp sweep_progress.cpp sweep_queues.cpp sweep_mpi_common.cpp
  cli_output.cpp cmd_schema.cpp cmd_draw.cpp cmd_fmt.cpp cmd_fmu.cpp)
target_link_libraries(superblock PRIVATE superblock_core superblock_analysis superblock_fmi Qt6::Core)
superblock_pch(superblock)
superblock_unity(superblock)
add_dependencies(superblock superblock_mat)  # --format mat loads it at run time
superblock_install(superblock DESTINATION ${CMAKE_INSTALL_BINDIR})

# superblock sweep under mpirun: MPI is optional; without it the stub runs one rank on threads.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_sources(superblock PRIVATE sweep_mpi.cpp)
  target_link_libraries(superblock PRIVATE MPI::MPI_CXX)
  message(STATUS "superblock sweep: MPI found (${MPI_CXX_LIBRARY_VERSION_STRING}); mpirun support on")
else()
  target_sources(superblock PRIVATE sweep_mpi_stub.cpp)
  message(STATUS "superblock sweep: MPI not found; sweeps run on threads only")
endif()

# superblock report runs scripts/report.py: installed next to the binary's share folder.
target_compile_definitions(superblock PRIVATE
  SUPERBLOCK_SOURCE_REPORT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/report.py")
install(PROGRAMS "${PROJECT_SOURCE_DIR}/scripts/report.py" DESTINATION "${CMAKE_INSTALL_DATADIR}/superblock")
