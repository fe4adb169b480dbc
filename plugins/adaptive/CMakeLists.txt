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
superblock_pch(superblock_adaptive_kernels)

superblock_add_plugin(superblock_adaptive NAME adaptive VERSION 0.1.0
    DESCRIPTION "The adaptive half of Pineiro (1987): Porter's PI model-following law with INTLIM (CTRL), Hagglund's recursive identifier of the step-response matrix with the Section 4.4.5 signal conditioning (ADAPT), and the model-following performance index P-INDX of eq (4-10)."
    SOURCES porter_pi_block.cpp hagglund_block.cpp performance_index_block.cpp block_params.cpp)
target_link_libraries(superblock_adaptive PRIVATE superblock_adaptive_kernels)
superblock_install(superblock_adaptive DESTINATION ${SUPERBLOCK_PLUGIN_INSTALL_DIR})
