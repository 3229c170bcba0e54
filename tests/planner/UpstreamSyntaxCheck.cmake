# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Compiles every .cpp under src/ompl/geometric/planners/bitstar2/ on its own with -fsyntax-only, -I src and OMPL's
# include directories only, the way an upstream OMPL tree would take the planner's files.
#   cmake -DCXX=<compiler> -DSOURCE_ROOT=<repo>/src -DINCLUDES=<dir>|<dir>... -DIMPLICIT=<dir>|... -P <this file>
# The sources are globbed when the test runs, so new files are checked without re-configuring.
cmake_minimum_required(VERSION 3.16)
string(REPLACE "|" ";" _includes "${INCLUDES}")
string(REPLACE "|" ";" _implicit "${IMPLICIT}")
set(_flags -std=c++17 -fsyntax-only -I ${SOURCE_ROOT})
foreach(_dir ${_includes})
    # Never pass the compiler's own system directories (-I /usr/include breaks #include_next in libstdc++).
    if(_dir AND NOT _dir IN_LIST _implicit AND NOT _dir STREQUAL "/usr/include")
        list(APPEND _flags -I ${_dir})
    endif()
endforeach()

file(GLOB_RECURSE _sources ${SOURCE_ROOT}/ompl/geometric/planners/bitstar2/*.cpp)
list(SORT _sources)
if(NOT _sources)
    message(FATAL_ERROR "no .cpp files under ${SOURCE_ROOT}/ompl/geometric/planners/bitstar2")
endif()
string(REPLACE ";" " " _shown "${_flags}")
set(_failed 0)
foreach(_src ${_sources})
    file(RELATIVE_PATH _rel ${SOURCE_ROOT} ${_src})
    execute_process(COMMAND ${CXX} ${_flags} ${_src}
        RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
    if(_rc EQUAL 0)
        message(STATUS "ok      ${_rel}")
    else()
        message(STATUS "FAILED  ${_rel}\n  ${CXX} ${_shown} ${_src}\n${_out}${_err}")
        math(EXPR _failed "${_failed} + 1")
    endif()
endforeach()
list(LENGTH _sources _count)
if(_failed GREATER 0)
    message(FATAL_ERROR "${_failed} of ${_count} planner sources do not compile on their own")
endif()
message(STATUS "all ${_count} planner sources compile on their own")
