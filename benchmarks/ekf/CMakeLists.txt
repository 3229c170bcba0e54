# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# EKF timing: microseconds per predict and per update (Google Benchmark).
if(NOT TARGET arcnav_ekf)
    message(STATUS "benchmarks/ekf: arcnav_ekf not built (ARCNAV_COMPONENTS?); skipping")
    return()
endif()
find_package(benchmark CONFIG QUIET)
if(NOT benchmark_FOUND)
    message(STATUS "Google Benchmark not found: skipping arcnav_ekf_benchmark")
    return()
endif()
add_executable(arcnav_ekf_benchmark ekf_benchmark.cpp)
target_link_libraries(arcnav_ekf_benchmark PRIVATE arcnav_ekf benchmark::benchmark)
target_compile_options(arcnav_ekf_benchmark PRIVATE -Wall -Wextra)
