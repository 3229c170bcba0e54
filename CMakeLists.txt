# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
cmake_minimum_required(VERSION 3.16)
project(arcnav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ARCNAV_BUILD_WORLD "Build the OctoMap 3D-world library (src/arcnav)" ON)
option(ARCNAV_BUILD_DEMOS "Build the demo applications (demos/)" ON)
option(ARCNAV_BUILD_BENCHMARKS "Build the benchmark programs (benchmarks/)" ON)
option(ARCNAV_BUILD_TESTS "Build the GoogleTest suites (tests/)" ON)
set(ARCNAV_COMPONENTS ".*" CACHE STRING "Regular expression of the sub-folders of demos/, benchmarks/ and tests/ to build")
set(ARCNAV_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address;undefined' or 'thread'")

option(ARCNAV_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; scripts/fuzz.sh sets it)" OFF)
if(ARCNAV_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "ARCNAV_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14 CC=clang-14")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(ARCNAV_SANITIZE)
    string(REPLACE ";" "," _san "${ARCNAV_SANITIZE}")
    add_compile_options(-fsanitize=${_san} -fno-omit-frame-pointer -g)
    add_link_options(-fsanitize=${_san})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(OMPLTarget)
include(Components)

# The planner (depends on OMPL alone) and its install/export rules.
add_subdirectory(src)

if(ARCNAV_BUILD_TESTS)
    enable_testing()
endif()

foreach(_dir demos benchmarks tests)
    string(TOUPPER ${_dir} _DIR)
    if(ARCNAV_BUILD_${_DIR} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/CMakeLists.txt)
        add_subdirectory(${_dir})
    endif()
endforeach()
