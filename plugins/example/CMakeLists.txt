# A minimal block plugin, built OUT OF TREE against an installed Superblock:
#   cmake -S plugins/example -B build-example -DCMAKE_PREFIX_PATH=<superblock prefix>
#   cmake --build build-example
#   superblock run --plugin-path build-example diagrams/examples/example_plugin_lag.json
cmake_minimum_required(VERSION 3.25)
project(superblock_example_plugin VERSION 1.0.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Superblock 0.1 REQUIRED)

superblock_add_plugin(superblock_example
  METADATA example_plugin.json
  SOURCES example_plugin.cpp first_order_lag.cpp)
