# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# arcnav_map_problems: planning problems in 3D maps through the 3D-world layer (src/arcnav): a map file (.bt/.ot,
# e.g. OctoMap's geb079.bt) or a simulator world (demos/sim: the built-in lab and corridor, or a world YAML)
# voxelized into a fully known OctoMap. Needs the world layer; the simulator is added here when no one else has.
if(NOT TARGET arcnav::world)
    message(STATUS "arcnav_map_problems: skipped (ARCNAV_BUILD_WORLD=OFF); the runner builds without 3D-map problems")
    return()
endif()
if(NOT TARGET arcnav_sim)
    add_subdirectory(${PROJECT_SOURCE_DIR}/demos/sim ${PROJECT_BINARY_DIR}/benchmarks/problems/maps/sim)
endif()

add_library(arcnav_map_problems STATIC src/MapProblems.cpp)
target_include_directories(arcnav_map_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcnav_map_problems PUBLIC arcnav_abstract_problems arcnav::world arcnav_sim)
target_compile_features(arcnav_map_problems PUBLIC cxx_std_17)
target_compile_options(arcnav_map_problems PRIVATE -Wall -Wextra)
