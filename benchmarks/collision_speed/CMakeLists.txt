# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# collision_speed: state checks per second of the mesh problems' collision checker (MeshCollisionChecker, margin 0)
# against a bare fcl::collide of the same models at the same poses. Not a test: run it by hand, see
# doc/benchmarks.md.
#   arcnav_collision_speed [--rounds R] [--poses N] [--seed S] [--sizes T...] [--min-time S] [--csv FILE]
# arcnav_benchmark_core comes from the runner component (added after this folder: the target is resolved at
# generation time), so this one is built only when the runner is.
if(NOT "runner" MATCHES "${ARCNAV_COMPONENTS}")
    message(STATUS "benchmarks/collision_speed: the runner (benchmarks/runner) is not built; skipping")
    return()
endif()
find_package(CLI11 REQUIRED)
add_executable(arcnav_collision_speed collision_speed.cpp)
target_link_libraries(arcnav_collision_speed PRIVATE arcnav_benchmark_core CLI11::CLI11)
target_compile_options(arcnav_collision_speed PRIVATE -Wall -Wextra)
