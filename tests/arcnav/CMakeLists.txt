# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# The world suite: the OctoMap 3D-world layer (src/arcnav), label "world".
if(NOT TARGET arcnav::world)
    return()
endif()

# Sample data is read in place, never copied: ../shared/data/octomap beside the repository, else the copy
# liboctomap-dev installs.
set(_candidates
    ${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data/octomap
    /usr/share/doc/liboctomap-dev/examples/data)
set(ARCNAV_OCTOMAP_DATA "" CACHE PATH "Folder with geb079.bt, scan.dat.bz2 and spherical_scan.graph")
if(NOT ARCNAV_OCTOMAP_DATA)
    foreach(_d ${_candidates})
        if(EXISTS ${_d}/geb079.bt)
            get_filename_component(_abs ${_d} ABSOLUTE)
            set(ARCNAV_OCTOMAP_DATA ${_abs} CACHE PATH "" FORCE)
            break()
        endif()
    endforeach()
endif()

file(GLOB _world_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(arcnav_world_tests ${_world_tests})
find_package(ZLIB REQUIRED)
target_link_libraries(arcnav_world_tests PRIVATE arcnav::world GTest::gtest GTest::gtest_main ZLIB::ZLIB)
target_compile_definitions(arcnav_world_tests PRIVATE ARCNAV_OCTOMAP_DATA="${ARCNAV_OCTOMAP_DATA}")
if(TARGET arcnav_cli)
    target_compile_definitions(arcnav_world_tests PRIVATE ARCNAV_CLI="$<TARGET_FILE:arcnav_cli>")
    add_dependencies(arcnav_world_tests arcnav_cli)
endif()
option(ARCNAV_WORLD_USE_BITSTAR2 "Link the 2BIT* planner into the world tests and the arcnav CLI" ON)
if(TARGET bitstar2::bitstar2 AND ARCNAV_WORLD_USE_BITSTAR2)
    target_link_libraries(arcnav_world_tests PRIVATE bitstar2::bitstar2)
    target_compile_definitions(arcnav_world_tests PRIVATE ARCNAV_HAVE_BITSTAR2=1)
endif()
gtest_discover_tests(arcnav_world_tests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS world
    DISCOVERY_TIMEOUT 60)
