# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
find_package(GTest REQUIRED)
include(GoogleTest)

# Every sub-folder with a CMakeLists.txt is one suite; each owns its own targets and ctest labels:
#   planner     - the 2BIT* suites (also run under ASan + UBSan by scripts/test.sh)
#   tsan        - the tests run under ThreadSanitizer
#   install     - the downstream find_package and upstream-tree checks
#   world       - the OctoMap 3D-world layer
#   benchmarks  - the benchmark runner, statistics and report
#   stack       - the navigation stack demos
arcnav_add_components()

# The one header style (licence block, include guards): scripts/check-headers.py.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
    add_test(NAME HeaderStyle COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-headers.py
                                      ${PROJECT_SOURCE_DIR})
    set_tests_properties(HeaderStyle PROPERTIES LABELS install)
endif()
