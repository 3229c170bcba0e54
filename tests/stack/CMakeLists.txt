# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# The navigation-stack suites (EKF, simulator, controller); ctest label "stack".
# They need demos/ekf and demos/sim (ARCNAV_COMPONENTS must let those through too, e.g. "ekf|sim|control|stack").
if(NOT TARGET arcnav_ekf OR NOT TARGET arcnav_sim)
    message(STATUS "tests/stack: arcnav_ekf or arcnav_sim not built (ARCNAV_COMPONENTS?); skipping the stack suites")
    return()
endif()
set(_stack_tests
    ekf_core_test.cpp
    ekf_config_test.cpp
    ekf_csv_test.cpp
    ekf_simulated_run_test.cpp
    ekf_gyro_bias_test.cpp
    ekf_input_guard_test.cpp
    sim_world_test.cpp
    sim_robot_test.cpp
    sim_person_test.cpp
    sim_indoor_worlds_test.cpp)
if(TARGET arcnav_control)
    list(APPEND _stack_tests control_test.cpp control_safety_test.cpp)
endif()

add_executable(stack_tests ${_stack_tests})
target_include_directories(stack_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
target_link_libraries(stack_tests PRIVATE arcnav_ekf arcnav_sim GTest::gtest GTest::gtest_main)
if(TARGET arcnav_control)
    target_link_libraries(stack_tests PRIVATE arcnav_control)
endif()
target_compile_options(stack_tests PRIVATE -Wall -Wextra)
target_compile_definitions(stack_tests PRIVATE ARCNAV_STACK_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
gtest_discover_tests(stack_tests PROPERTIES LABELS stack DISCOVERY_TIMEOUT 30)

# The command-line tools end to end (record -> fuse -> compare; a bad config fails clearly).
if(TARGET arcnav_sim_record AND TARGET arcnav_ekf_fuse)
    add_test(NAME StackApps.RecordFuseAndCompareWithGroundTruth
             COMMAND ${CMAKE_COMMAND} -DRECORD=$<TARGET_FILE:arcnav_sim_record> -DFUSE=$<TARGET_FILE:arcnav_ekf_fuse>
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/tmp/apps -P ${CMAKE_CURRENT_SOURCE_DIR}/apps_test.cmake)
    set_tests_properties(StackApps.RecordFuseAndCompareWithGroundTruth PROPERTIES LABELS stack TIMEOUT 60)
endif()
