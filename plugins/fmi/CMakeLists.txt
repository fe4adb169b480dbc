# The fmi plugin: the FMU block (FMI 2.0 and 3.0 model exchange and co-simulation), on the FMU
# archive and model-description reader of core/fmi (superblock_fmi).
superblock_add_plugin(superblock_fmi_plugin NAME fmi VERSION 0.1.0
  DESCRIPTION "The FMU block: Functional Mock-up Units (FMI 2.0 and 3.0) by model exchange or co-simulation"
  SOURCES
    fmu_block.cpp
    instance_common.cpp
    fmi2_instance.cpp
    fmi3_instance.cpp)
superblock_install(superblock_fmi_plugin DESTINATION ${SUPERBLOCK_PLUGIN_INSTALL_DIR})
target_link_libraries(superblock_fmi_plugin PRIVATE superblock_fmi ${CMAKE_DL_LIBS})
