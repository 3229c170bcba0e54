# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# arcnav_benchmark_planners: the planner registry (2BIT* and every peer planner of the linked OMPL, by name).
# Depends on OMPL and the planner alone. Added by benchmarks/ or, when benchmarks are off, by tests/planner (whose
# OMPL-style suite runs every optimizing planner of the registry).
add_library(arcnav_benchmark_planners STATIC src/Planners.cpp)
target_include_directories(arcnav_benchmark_planners PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcnav_benchmark_planners PUBLIC arcnav::planners bitstar2::bitstar2 arcnav::ompl)
target_compile_features(arcnav_benchmark_planners PUBLIC cxx_std_17)
target_compile_options(arcnav_benchmark_planners PRIVATE -Wall -Wextra)
set_target_properties(arcnav_benchmark_planners PROPERTIES POSITION_INDEPENDENT_CODE ON)
