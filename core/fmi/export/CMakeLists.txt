# superblock export-fmu (in core/fmi/, beside the reader and the archive it uses): the thin FMU binary (C, links only libc), the FMU runtime it loads (the
# engine's stepping form behind the FMI 3 and FMI 2 co-simulation functions), and the exporter the
# CLI links. Both libraries are built next to libsuperblock.so, where the exporter finds them.
enable_language(C)

add_library(superblock_fmu_loader SHARED loader.c)
set_target_properties(superblock_fmu_loader PROPERTIES OUTPUT_NAME superblock_fmu_loader C_STANDARD 11
  C_VISIBILITY_PRESET default)
target_include_directories(superblock_fmu_loader PRIVATE "${PROJECT_SOURCE_DIR}/core/include")
target_link_libraries(superblock_fmu_loader PRIVATE ${CMAKE_DL_LIBS})
# Nothing of the build tree in its search path: it must work from the unpacked FMU alone.
set_target_properties(superblock_fmu_loader PROPERTIES SKIP_BUILD_RPATH ON INSTALL_RPATH "")
superblock_install(superblock_fmu_loader DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_library(superblock_fmu_runtime SHARED runtime.cpp)
set_target_properties(superblock_fmu_runtime PROPERTIES OUTPUT_NAME superblock_fmu_runtime
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(superblock_fmu_runtime PRIVATE "${PROJECT_SOURCE_DIR}/core")
target_link_libraries(superblock_fmu_runtime PRIVATE superblock_core Qt6::Core)
superblock_install(superblock_fmu_runtime DESTINATION ${CMAKE_INSTALL_LIBDIR})

add_library(superblock_fmu_export STATIC export_fmu.cpp)
target_include_directories(superblock_fmu_export PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}"
  PRIVATE "${PROJECT_SOURCE_DIR}/core")
target_link_libraries(superblock_fmu_export PUBLIC superblock_core PRIVATE superblock_fmi Qt6::Core ${CMAKE_DL_LIBS})
# The CLI needs them at export time, not to link.
add_dependencies(superblock_fmu_export superblock_fmu_loader superblock_fmu_runtime)
