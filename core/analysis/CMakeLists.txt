# Analysis tools (linearization, plant properties): a library of their own on top of the core, used
# by the superblock CLI (linearize, analyze) and tests/analysis.
add_library(superblock_analysis STATIC linearize.cpp properties.cpp report.cpp)
target_link_libraries(superblock_analysis PUBLIC superblock_core)
# simulate_internal.hpp: the integrators simulate() uses, so a frame is the real step loop.
target_include_directories(superblock_analysis PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
