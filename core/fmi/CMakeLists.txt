# FMI support shared by the FMU block (plugins/fmi), the exporter and the CLI (fmu info): the
# model description reader (QXmlStreamReader) and the archive (libzip). A library of its own so
# that the core does not link libzip.
find_package(PkgConfig REQUIRED)
pkg_check_modules(libzip REQUIRED IMPORTED_TARGET libzip)
add_library(superblock_fmi SHARED model_description.cpp archive.cpp)
set_target_properties(superblock_fmi PROPERTIES OUTPUT_NAME superblock_fmi)
target_link_libraries(superblock_fmi PUBLIC superblock_core Qt6::Core PRIVATE PkgConfig::libzip)
# cache/private_dir.hpp: the rule of every cache folder.
target_include_directories(superblock_fmi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
superblock_install(superblock_fmi DESTINATION ${CMAKE_INSTALL_LIBDIR})
add_subdirectory(export)
