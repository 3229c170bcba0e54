# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# arcnav_abstract_problems: abstract OMPL problems (box worlds in R^n, SE(2), SE(3), Dubins; a wall with a
# narrow gap; an empty world and a world with a known optimum; a 2D grid map; after OMPL's demos, a kinematic
# chain in a narrow horn and a thin corridor along the hypercube's edges) shared by the planner tests
# and the benchmarks. Depends on OMPL alone. Added by benchmarks/ or, when benchmarks are off, by tests/.
add_library(arcnav_abstract_problems STATIC
    src/BoxWorld.cpp
    src/HypercubeCorridor.cpp
    src/KinematicChain.cpp
    src/Problems.cpp)
target_include_directories(arcnav_abstract_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcnav_abstract_problems PUBLIC arcnav::ompl)
target_compile_features(arcnav_abstract_problems PUBLIC cxx_std_17)
target_compile_options(arcnav_abstract_problems PRIVATE -Wall -Wextra)
set_target_properties(arcnav_abstract_problems PROPERTIES POSITION_INDEPENDENT_CODE ON)
