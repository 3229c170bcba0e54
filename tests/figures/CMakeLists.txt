# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# The picture captions (demos/figures): titles, legends, scale bars; label "stack".
if(NOT TARGET arcnav_figures)
    return()
endif()
add_executable(figures_tests figures_test.cpp)
target_link_libraries(figures_tests PRIVATE arcnav::figures GTest::gtest GTest::gtest_main)
target_compile_options(figures_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(figures_tests PROPERTIES LABELS stack DISCOVERY_TIMEOUT 30)
