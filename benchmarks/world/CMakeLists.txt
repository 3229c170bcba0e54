# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# The world layer's speed figures: fast engine vs FCL, mapping vs OcTree::insertPointCloud, and the
# distance-field window's memory. Not a test: run it by hand, see doc/world.md.
if(NOT TARGET arcnav::world)
    return()
endif()
find_package(CLI11 REQUIRED)
set(_data ${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data/octomap)
if(NOT EXISTS ${_data}/geb079.bt)
    set(_data /usr/share/doc/liboctomap-dev/examples/data)
endif()
get_filename_component(_data ${_data} ABSOLUTE)
add_executable(arcnav_world_benchmark world_benchmark.cpp)
target_link_libraries(arcnav_world_benchmark PRIVATE arcnav::world CLI11::CLI11)
target_compile_definitions(arcnav_world_benchmark PRIVATE ARCNAV_OCTOMAP_DATA="${_data}")
target_compile_options(arcnav_world_benchmark PRIVATE -Wall -Wextra)

# Mapping at sensor rate: full depth frames into a growing octree, Mapper vs OctoMap. See doc/world.md.
add_executable(arcnav_mapping_benchmark mapping_benchmark.cpp)
target_link_libraries(arcnav_mapping_benchmark PRIVATE arcnav::world CLI11::CLI11)
target_compile_options(arcnav_mapping_benchmark PRIVATE -Wall -Wextra)
