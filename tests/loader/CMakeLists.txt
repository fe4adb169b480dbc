superblock_add_test(test_loader
  SOURCES test_json.cpp test_variables.cpp test_params.cpp test_structure.cpp test_superblock.cpp
          test_extends.cpp test_simulation.cpp test_units.cpp)
target_compile_definitions(test_loader PRIVATE
  LOADER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# The loader's host-internal modules, tested directly: the table of simulation keys
# (load/simulation.hpp) and units (load/units.hpp).
target_include_directories(test_loader PRIVATE "${PROJECT_SOURCE_DIR}/core")
