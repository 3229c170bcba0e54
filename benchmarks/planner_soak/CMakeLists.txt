# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# planner_soak: one 2BIT* object per space answering thousands of consecutive queries (new start, goal and problem
# definition each time), as MoveIt uses a planner, in the 3D maps of benchmarks/problems/sets/maps3d.yaml (geb079 R^3
# sphere, lab SE(2) ground robot, geb079 SE(3) box); every path re-validated, resident memory tracked. Not a test:
# run it by hand, see doc/reliability.md.
#   planner_soak [--queries N] [--time T|LO:HI] [--seed S] [--out DIR] [--map PATH] [--set FILE] [--space NAME...]
# The problems come from the runner's problem-set reader and factory (arcnav_benchmark_core, from the runner component,
# added after this folder: the target is resolved at generation time), so this one is built only when the runner is,
# and with the 3D-world layer (the map problems).
if(NOT "runner" MATCHES "${ARCNAV_COMPONENTS}")
    message(STATUS "benchmarks/planner_soak: the runner (benchmarks/runner) is not built; skipping")
    return()
endif()
if(NOT TARGET arcnav::world)
    message(STATUS "benchmarks/planner_soak: skipped (ARCNAV_BUILD_WORLD=OFF; its problems are 3D maps)")
    return()
endif()
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
add_executable(planner_soak main.cpp)
target_link_libraries(planner_soak PRIVATE arcnav_benchmark_core bitstar2::bitstar2 CLI11::CLI11 Threads::Threads)
target_compile_options(planner_soak PRIVATE -Wall -Wextra)
# The default problem set: the source tree's maps3d.yaml (--set overrides it).
target_compile_definitions(planner_soak PRIVATE
    PLANNER_SOAK_DEFAULT_SET="${PROJECT_SOURCE_DIR}/benchmarks/problems/sets/maps3d.yaml")
