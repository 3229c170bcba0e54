# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# What the project hands to OMPL, labelled "install" with the other checks of how the planner leaves this repository
# (the upstream-tree and downstream checks of tests/planner): the reproducers of its reports, and the upstream pull
# request's script (scripts/upstream/make-pr.sh), run on a small fake OMPL tree that the test makes in a temporary
# folder (no OMPL sources needed, only bash, git and python3).
find_program(ARCNAV_BASH bash)
find_program(ARCNAV_GIT git)

# The reproducers of the faults reported to OMPL (scripts/upstream/reports/NAME/repro.cpp), each built against the
# OMPL this build links and run by report-test.sh, which passes while the reproducer shows its fault or reports it
# fixed: a report that no longer describes what OMPL does fails. Reproducers that need VAMP are built by their own
# instructions only.
set(ARCNAV_UPSTREAM_REPORTS
    aitstar-clear-before-setup
    aorrtc-clear-and-setup
    aorrtc-straight-line-path
    blitstar-clear
    blitstar-parent-cycle
    dubins-distance-assertion
    eitstar-own-edge-checks
    sorrtstar-empty-informed-set)
if(ARCNAV_BASH)
    foreach(report IN LISTS ARCNAV_UPSTREAM_REPORTS)
        set(target upstream_report_${report})
        string(REPLACE "-" "_" target ${target})
        add_executable(${target} ${PROJECT_SOURCE_DIR}/scripts/upstream/reports/${report}/repro.cpp)
        target_link_libraries(${target} PRIVATE arcnav::ompl)
        add_test(NAME ${target} COMMAND ${ARCNAV_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/report-test.sh
                                         $<TARGET_FILE:${target}>)
        set_tests_properties(${target} PROPERTIES LABELS install TIMEOUT 60 SKIP_RETURN_CODE 77)
    endforeach()
endif()

find_package(Python3 COMPONENTS Interpreter QUIET)
# The script copies the planner's files as git lists them, so the source tree must be a git work tree.
if(NOT ARCNAV_BASH OR NOT ARCNAV_GIT OR NOT Python3_FOUND OR NOT EXISTS ${PROJECT_SOURCE_DIR}/.git)
    message(STATUS "tests/upstream: bash, git, python3 or .git missing; upstream_make_pr_script is not added")
    return()
endif()
add_test(NAME upstream_make_pr_script COMMAND ${ARCNAV_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/make-pr-test.sh
                                              ${PROJECT_SOURCE_DIR})
set_tests_properties(upstream_make_pr_script PROPERTIES LABELS install TIMEOUT 120)
add_test(NAME upstream_make_fix_branches_script
         COMMAND ${ARCNAV_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/make-fix-branches-test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(upstream_make_fix_branches_script PROPERTIES LABELS install TIMEOUT 120)
