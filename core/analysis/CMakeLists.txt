# Analysis tools (linearization, plant properties): a library of their own on top of the core, used
# by the superblock CLI (linearize, analyze) and tests/analysis.
# LTI mathematics (ZOH discretisation, step-response matrix, difference equation), shared by the
# analysis tools and the aero and adaptive plugins.
add_library(superblock_lti STATIC lti.cpp)
target_link_libraries(superblock_lti PUBLIC superblock_core Eigen3::Eigen)

add_library(superblock_analysis STATIC linearize.cpp properties.cpp report.cpp)
target_link_libraries(superblock_analysis PUBLIC superblock_core superblock_lti)
# simulate/simulate_internal.hpp: the integrators simulate() uses, so a frame is the real step loop.
target_include_directories(superblock_analysis PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
