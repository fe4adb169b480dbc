superblock_add_test(test_loader
  SOURCES test_json.cpp test_variables.cpp test_params.cpp test_structure.cpp test_superblock.cpp
          test_extends.cpp test_simulation.cpp loader_fixture.cpp)
# The host-internal table of simulation keys (load/simulation.hpp).
target_include_directories(test_loader PRIVATE "${PROJECT_SOURCE_DIR}/core")
target_compile_definitions(test_loader PRIVATE
  LOADER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
