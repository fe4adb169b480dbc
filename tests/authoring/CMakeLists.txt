# Authoring tools (issue 8): schema, fmt, draw, blocks --markdown, near-miss suggestions.
superblock_add_test(test_authoring
  SOURCES test_schema.cpp test_fmt.cpp test_draw.cpp test_blocks_markdown.cpp test_near_miss.cpp test_format_doc.cpp
          ${PROJECT_SOURCE_DIR}/tests/cli/cli_helpers.cpp
  PLUGINS superblock superblock_std superblock_aero superblock_adaptive)
# The tests/cli helpers; core/ for the host-internal table of simulation keys (load/simulation.hpp).
target_include_directories(test_authoring PRIVATE "${PROJECT_SOURCE_DIR}/tests/cli" "${PROJECT_SOURCE_DIR}/core")

# The shipped diagrams validate against the shipped schema and the invalid corpus does not, with
# a maintained validator (Debian's python3-jsonschema, Draft202012Validator).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME authoring.schema_validates_corpus
    COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/validate_schema.py" "${PROJECT_SOURCE_DIR}")
endif()
