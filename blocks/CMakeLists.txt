# The standard block library, itself a plugin loaded through the same interface as users' plugins.
# WIP (SDK conversion): the converted sources; back to a GLOB when all are.
set(SUPERBLOCK_STD_SOURCES gain.cpp sum.cpp integrator.cpp saturation.cpp switch.cpp table.cpp unit_delay.cpp
    state_space.cpp transfer_function.cpp state_space_model.cpp)
if(SUPERBLOCK_STD_SOURCES)
  superblock_add_plugin(superblock_std NAME std VERSION 0.1.0
    DESCRIPTION "Standard block library: sources, math, routing, continuous and discrete linear systems, nonlinearities"
    SOURCES ${SUPERBLOCK_STD_SOURCES}
    KERNELS kernels/math.hpp kernels/continuous.hpp kernels/nonlinear.hpp kernels/routing.hpp kernels/sources.hpp)
  install(TARGETS superblock_std LIBRARY DESTINATION ${SUPERBLOCK_PLUGIN_INSTALL_DIR})
endif()
