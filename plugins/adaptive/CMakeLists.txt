# Kernels: plain C++ (Eigen; lti from the core), embeddable outside Superblock.
add_library(superblock_adaptive_kernels STATIC
  src/hagglund_estimator.cpp
  src/covariance_estimator.cpp
  src/data_conditioning.cpp
  src/porter_pi.cpp
  src/performance_index.cpp
  src/identifier.cpp)
set_target_properties(superblock_adaptive_kernels PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(superblock_adaptive_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(superblock_adaptive_kernels PUBLIC superblock_core superblock_lti Eigen3::Eigen)

if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/adaptive_plugin.cpp")
  superblock_add_plugin(superblock_adaptive METADATA adaptive_plugin.json SOURCES
    adaptive_plugin.hpp adaptive_plugin.cpp
    porter_pi_block.cpp hagglund_block.cpp performance_index_block.cpp block_params.cpp)
  target_link_libraries(superblock_adaptive PRIVATE superblock_adaptive_kernels)
  install(TARGETS superblock_adaptive LIBRARY DESTINATION ${SUPERBLOCK_PLUGIN_INSTALL_DIR})
endif()
