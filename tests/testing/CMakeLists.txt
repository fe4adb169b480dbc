# The test kit itself (superblock/testing.hpp): signals, results, registries, the bench, diagrams, helpers.
superblock_add_test(test_kit SOURCES test_kit.cpp PLUGINS superblock_std)
