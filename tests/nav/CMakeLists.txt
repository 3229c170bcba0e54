# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# The navigation stack end to end (`arcnav demo --short`, `arcnav compare-2d`) and its bad-input errors; label "stack".
if(NOT TARGET arcnav_nav OR NOT TARGET arcnav_cli)
    message(STATUS "tests/nav: arcnav_nav or the arcnav CLI not built; skipping")
    return()
endif()
add_executable(nav_tests nav_demo_test.cpp nav_bad_data_test.cpp nav_people_test.cpp nav_contact_test.cpp)
# nav_contact_test.cpp checks the run's contact count (demos/nav/src/WorldContact.h) directly.
target_include_directories(nav_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common ${PROJECT_SOURCE_DIR}/demos/nav/src)
target_link_libraries(nav_tests PRIVATE arcnav_nav GTest::gtest GTest::gtest_main)
target_compile_options(nav_tests PRIVATE -Wall -Wextra)
target_compile_definitions(nav_tests PRIVATE ARCNAV_NAV_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
                                             ARCNAV_CLI="$<TARGET_FILE:arcnav_cli>")
add_dependencies(nav_tests arcnav_cli)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
# The crowd of three runs alone: the demo's planner works to a wall-clock budget, so with another demo beside it on
# two cores the run takes another course, in which a give-way comes too late (a contact while braking at 0.15 m/s;
# alone it passes). What a loaded machine does to the robot is for the batches to measure, not for this test.
set(_serial NavPeople.CrowdOfThreeIsNeverDrivenInto)
gtest_discover_tests(nav_tests TEST_FILTER "-${_serial}" PROPERTIES LABELS stack TIMEOUT 120 DISCOVERY_TIMEOUT 30)
gtest_discover_tests(nav_tests TEST_FILTER "${_serial}" PROPERTIES LABELS stack TIMEOUT 120 RUN_SERIAL TRUE
                     DISCOVERY_TIMEOUT 30)
