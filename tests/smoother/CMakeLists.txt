# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# The path smoother's suite (demos/smoother); ctest label "stack".
if(NOT TARGET arcnav_smoother)
    message(STATUS "tests/smoother: arcnav_smoother not built (ARCNAV_COMPONENTS? CHOLMOD?); skipping its suite")
    return()
endif()
add_executable(smoother_tests path_smoother_test.cpp)
target_link_libraries(smoother_tests PRIVATE arcnav_smoother GTest::gtest GTest::gtest_main)
target_compile_options(smoother_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(smoother_tests PROPERTIES LABELS stack DISCOVERY_TIMEOUT 30)
