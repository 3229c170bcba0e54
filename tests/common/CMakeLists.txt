# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# The common layer's suite (src/arcnav/common: errors, YAML fields, progress, tables, TUM, paths); ctest label
# "stack". UnitCubeStl.h here is shared by the world and benchmark suites.
if(NOT TARGET arcnav_common)
    return()
endif()
add_executable(common_tests CommonTest.cpp)
target_link_libraries(common_tests PRIVATE arcnav_common GTest::gtest GTest::gtest_main)
target_compile_options(common_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(common_tests PROPERTIES LABELS stack DISCOVERY_TIMEOUT 30)
