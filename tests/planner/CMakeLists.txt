# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# The 2BIT* planner suites (GoogleTest, run by ctest). Every test is labelled "planner" (the set that
# AddressSanitizer + UBSan run); the thread-progress test is also labelled "tsan" (the ThreadSanitizer set).
# No test asserts on time: budgets are counts of termination-condition evaluations or "until solved", with a
# clock only as a safety cap.

# The abstract problems live with the benchmarks; when those are off, add them here.
if(NOT TARGET arcnav_abstract_problems)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../benchmarks/problems/abstract
        ${PROJECT_BINARY_DIR}/benchmarks/problems/abstract)
endif()

# The planner registry (2BIT* and the linked OMPL's peers), for the suite every optimizing planner must pass.
if(NOT TARGET arcnav_benchmark_planners)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../../benchmarks/planners ${PROJECT_BINARY_DIR}/benchmarks/planners)
endif()

add_library(bitstar2_test_support STATIC TestSupport.cpp)
target_include_directories(bitstar2_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bitstar2_test_support PUBLIC bitstar2::bitstar2 arcnav_abstract_problems GTest::gtest)
target_compile_options(bitstar2_test_support PRIVATE -Wall -Wextra)

# bitstar2_test(<name> LABELS <label>... SOURCES <file>...)
function(bitstar2_test name)
    cmake_parse_arguments(ARG "" "" "LABELS;SOURCES" ${ARGN})
    add_executable(${name} ${ARG_SOURCES} TestMain.cpp)
    target_link_libraries(${name} PRIVATE bitstar2_test_support)
    target_compile_options(${name} PRIVATE -Wall -Wextra)
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS NO_PRETTY_VALUES
        PROPERTIES TIMEOUT 900)
    # gtest_discover_tests (CMake < 3.28) flattens a list-valued property, so several labels would become separate
    # property names. Set them in a script ctest includes after the discovered tests (whose names it lists).
    # Under sanitizers, make UBSan findings fail the test (ASan and TSan fail it by default).
    set(_script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${_script}
        "foreach(_t IN LISTS ${name}_TESTS)\n"
        "    set_tests_properties(\"\${_t}\" PROPERTIES LABELS \"${ARG_LABELS}\"\n"
        "        ENVIRONMENT \"UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1\")\n"
        "endforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_script})
endfunction()

# Seeds OMPL's RNG and prints one solve's result (OMPL's seed can be set once per process).
add_executable(bitstar2_seeded_run SeededRun.cpp)
target_link_libraries(bitstar2_seeded_run PRIVATE bitstar2_test_support)

bitstar2_test(bitstar2_test_problems LABELS planner SOURCES ProblemsTest.cpp)
bitstar2_test(bitstar2_test_solve LABELS planner SOURCES SolveTest.cpp)
bitstar2_test(bitstar2_test_anytime LABELS planner SOURCES AnytimeTest.cpp)
bitstar2_test(bitstar2_test_graph_optimality LABELS planner SOURCES GraphOptimalityTest.cpp)
bitstar2_test(bitstar2_test_stuck_tree LABELS planner SOURCES StuckTreeTest.cpp)
bitstar2_test(bitstar2_test_root_draws LABELS planner SOURCES RootDrawsTest.cpp)
bitstar2_test(bitstar2_test_shortcut LABELS planner SOURCES ShortcutTest.cpp)
bitstar2_test(bitstar2_test_edge_cache LABELS planner SOURCES EdgeCacheTest.cpp)
bitstar2_test(bitstar2_test_memory LABELS planner SOURCES MemoryTest.cpp)
bitstar2_test(bitstar2_test_search_queue LABELS planner SOURCES SearchQueueTest.cpp)
bitstar2_test(bitstar2_test_status LABELS planner SOURCES StatusTest.cpp)
bitstar2_test(bitstar2_test_goal_region LABELS planner SOURCES GoalRegionTest.cpp)
bitstar2_test(bitstar2_test_interface LABELS planner SOURCES InterfaceTest.cpp)
target_compile_definitions(bitstar2_test_interface PRIVATE BITSTAR2_SEEDED_RUN="$<TARGET_FILE:bitstar2_seeded_run>")
add_dependencies(bitstar2_test_interface bitstar2_seeded_run)
bitstar2_test(bitstar2_test_threads LABELS planner tsan SOURCES ThreadTest.cpp)
bitstar2_test(bitstar2_test_optimizing LABELS planner SOURCES OptimizingPlannersTest.cpp)
target_link_libraries(bitstar2_test_optimizing PRIVATE arcnav_benchmark_planners)

# --- The upstream-tree check: every .cpp of the planner folder compiles on its own against OMPL's headers, with
# only -I src (no generated files, no project flags), as an OMPL source tree would take it.
if(DEFINED OMPL_INCLUDE_DIRS)
    set(_ompl_includes ${OMPL_INCLUDE_DIRS})
elseif(TARGET ompl::ompl)
    set(_ompl_includes "$<TARGET_PROPERTY:ompl::ompl,INTERFACE_INCLUDE_DIRECTORIES>")
endif()
add_test(NAME bitstar2_upstream_tree_compiles
    COMMAND ${CMAKE_COMMAND}
        -DCXX=${CMAKE_CXX_COMPILER}
        -DSOURCE_ROOT=${PROJECT_SOURCE_DIR}/src
        "-DINCLUDES=$<JOIN:${_ompl_includes},|>"
        "-DIMPLICIT=$<JOIN:${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES},|>"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/UpstreamSyntaxCheck.cmake)
set_tests_properties(bitstar2_upstream_tree_compiles PROPERTIES LABELS "planner;install" TIMEOUT 900)

# --- The downstream check: install this build into a temporary prefix, configure tests/downstream against it with
# find_package(bitstar2), build it and run it. The downstream project is not part of this build.
set(_downstream_flags "")
if(ARCNAV_SANITIZE)
    string(REPLACE ";" "," _san "${ARCNAV_SANITIZE}")
    set(_downstream_flags "-fsanitize=${_san} -fno-omit-frame-pointer")
endif()
set(_build_type "${CMAKE_BUILD_TYPE}")
if(NOT _build_type)
    set(_build_type Release)
endif()
add_test(NAME bitstar2_downstream_find_package
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/downstream/run.sh
        ${PROJECT_BINARY_DIR}
        ${CMAKE_CURRENT_BINARY_DIR}/downstream-work
        ${CMAKE_COMMAND}
        ${CMAKE_CXX_COMPILER}
        ${_build_type}
        "${_downstream_flags}")
set_tests_properties(bitstar2_downstream_find_package PROPERTIES LABELS "planner;install" TIMEOUT 900)
