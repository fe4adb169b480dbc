# The plugin SDK itself (core/include/superblock/sdk): the declaration and what derives from it, the
# parameters bound to members, one step law in both modes (std's kernels), misuse errors.
superblock_add_test(test_sdk SOURCES test_declaration.cpp test_params.cpp test_kernels.cpp PLUGINS superblock_std)
