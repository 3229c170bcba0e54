# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Tests of the benchmark infrastructure (ctest label "benchmarks"): the runner's unit tests (GoogleTest), the
# report's statistics against hand computations, malformed configurations, and a tiny sweep end to end (runner,
# ompl_benchmark_statistics via benchmarks/shard/merge.sh, database checks, report).
if(NOT TARGET arcnav_benchmark)
    message(STATUS "tests/benchmarks: the runner (benchmarks/runner) is not built; skipping")
    return()
endif()

# Debian's interpreter (python3-matplotlib and ompl_benchmark_statistics live there), not one earlier on PATH.
find_program(ARCNAV_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ARCNAV_PYTHON3)
    find_program(ARCNAV_PYTHON3 python3 REQUIRED)
endif()

add_executable(benchmark_runner_test RunnerTest.cpp)
target_link_libraries(benchmark_runner_test PRIVATE arcnav_benchmark_core GTest::gtest_main)
target_compile_options(benchmark_runner_test PRIVATE -Wall -Wextra)
gtest_discover_tests(benchmark_runner_test TEST_PREFIX "benchmarks." PROPERTIES LABELS benchmarks)

# The OMPL.app-style .cfg problems (meshes and configurations from the source tree).
add_executable(benchmark_cfg_test CfgTest.cpp CfgOmplAppTest.cpp)
target_link_libraries(benchmark_cfg_test PRIVATE arcnav_benchmark_core GTest::gtest_main)
target_compile_definitions(benchmark_cfg_test PRIVATE ARCNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(benchmark_cfg_test PRIVATE -Wall -Wextra)
gtest_discover_tests(benchmark_cfg_test TEST_PREFIX "benchmarks." PROPERTIES LABELS benchmarks)

# The 3D-map problems (when the runner has them: the 3D-world layer is built).
if(TARGET arcnav_map_problems)
    add_executable(benchmark_map_test MapProblemTest.cpp)
    target_link_libraries(benchmark_map_test PRIVATE arcnav_benchmark_core arcnav_map_problems GTest::gtest_main)
    target_compile_definitions(benchmark_map_test PRIVATE ARCNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_compile_options(benchmark_map_test PRIVATE -Wall -Wextra)
    gtest_discover_tests(benchmark_map_test TEST_PREFIX "benchmarks." PROPERTIES LABELS benchmarks)
endif()

add_test(NAME benchmarks.report_statistics
    COMMAND ${ARCNAV_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_benchstats.py)

set(_maps_flag)
if(TARGET arcnav_map_problems)
    set(_maps_flag --maps)
endif()
add_test(NAME benchmarks.malformed_configs
    COMMAND ${ARCNAV_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_errors.py --runner $<TARGET_FILE:arcnav_benchmark>
            ${_maps_flag})
add_test(NAME benchmarks.tiny_sweep
    COMMAND ${ARCNAV_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.py --runner $<TARGET_FILE:arcnav_benchmark>
            --work ${CMAKE_CURRENT_BINARY_DIR}/tiny_sweep ${_maps_flag})
add_test(NAME benchmarks.cfg_sweep
    COMMAND ${ARCNAV_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_cfg_sweep.py --runner $<TARGET_FILE:arcnav_benchmark>
            --work ${CMAKE_CURRENT_BINARY_DIR}/cfg_sweep)
add_test(NAME benchmarks.first_solution
    COMMAND ${ARCNAV_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_first_solution.py
            --tool $<TARGET_FILE:arcnav_first_solution>)
set_tests_properties(benchmarks.report_statistics benchmarks.malformed_configs benchmarks.tiny_sweep
    benchmarks.cfg_sweep benchmarks.first_solution PROPERTIES LABELS benchmarks)
set_tests_properties(benchmarks.cfg_sweep PROPERTIES TIMEOUT 300)
set_tests_properties(benchmarks.tiny_sweep PROPERTIES TIMEOUT 300)

# The MotionBenchMaker converter and driver without VAMP (a point robot as collision checker).
if(TARGET arcnav_mbm_core)
    add_executable(mbm_point_driver MbmPointDriver.cpp)
    target_link_libraries(mbm_point_driver PRIVATE arcnav_mbm_core)
    target_compile_options(mbm_point_driver PRIVATE -Wall -Wextra)
    add_test(NAME benchmarks.mbm_tools
        COMMAND ${ARCNAV_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_mbm.py --driver $<TARGET_FILE:mbm_point_driver>
                --work ${CMAKE_CURRENT_BINARY_DIR}/mbm_tools)
    set_tests_properties(benchmarks.mbm_tools PROPERTIES LABELS benchmarks TIMEOUT 300)
endif()

# The problems after OMPL's demo benchmarks (kinematic chain, hypercube corridor).
add_executable(benchmark_demo_problems_test OmplDemoProblemsTest.cpp)
target_link_libraries(benchmark_demo_problems_test PRIVATE arcnav_benchmark_core GTest::gtest_main)
target_compile_options(benchmark_demo_problems_test PRIVATE -Wall -Wextra)
gtest_discover_tests(benchmark_demo_problems_test TEST_PREFIX "benchmarks." PROPERTIES LABELS benchmarks)
