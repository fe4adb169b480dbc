# A minimal block plugin, built out of tree against an installed Superblock (README.md).
cmake_minimum_required(VERSION 3.25)
project(superblock_example_plugin VERSION 1.0.0 LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Superblock 0.1 REQUIRED)
superblock_add_plugin(superblock_example NAME example DESCRIPTION "A minimal custom block: the first-order lag K/(tau s + 1)."
  SOURCES first_order_lag.cpp)
