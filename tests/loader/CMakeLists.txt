superblock_add_test(test_loader
  SOURCES test_json.cpp test_variables.cpp test_params.cpp test_structure.cpp test_superblock.cpp
          test_extends.cpp)
target_compile_definitions(test_loader PRIVATE
  LOADER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
