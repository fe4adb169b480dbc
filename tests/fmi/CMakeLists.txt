# FMI support: the model description reader, the archive and its cache (superblock_fmi); the
# archive tests write hostile zips with libzip directly.
find_package(PkgConfig REQUIRED)
pkg_check_modules(libzip REQUIRED IMPORTED_TARGET libzip)
superblock_add_test(test_fmi_core
  SOURCES test_model_description.cpp test_archive.cpp
  LIBS superblock_fmi PkgConfig::libzip)
