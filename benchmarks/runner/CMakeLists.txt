# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# arcnav_benchmark: the benchmark runner (ompl::tools::Benchmark on YAML problem sets). See doc/benchmarks.md.
find_package(CLI11 REQUIRED)
find_package(fcl REQUIRED)     # Debian libfcl-dev (0.7): mesh-vs-mesh collision of the .cfg problems

# The abstract problems are a sibling component; add them here when no one else has (e.g. when only this
# component is selected by ARCNAV_COMPONENTS).
if(NOT TARGET arcnav_abstract_problems)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../problems/abstract ${PROJECT_BINARY_DIR}/benchmarks/problems/abstract)
endif()

if(NOT TARGET arcnav_benchmark_planners)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../planners ${PROJECT_BINARY_DIR}/benchmarks/planners)
endif()

# The 3D-map problems (octomap, sim_world kinds) need the 3D-world layer; without it the runner reports them as
# unavailable.
if(TARGET arcnav::world AND NOT TARGET arcnav_map_problems)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../problems/maps ${PROJECT_BINARY_DIR}/benchmarks/problems/maps)
endif()

add_library(arcnav_benchmark_core STATIC
    src/Config.cpp
    src/MeshProblem.cpp
    src/OmplAppConfig.cpp
    src/ProblemFactory.cpp
    src/Runner.cpp)
# MapProblemOptions.h (dependency-free) is read by the configuration reader with or without the 3D-world layer.
target_include_directories(arcnav_benchmark_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    ${CMAKE_CURRENT_SOURCE_DIR}/../problems/maps/include)
# arcnav::common reads the configurations (yaml-cpp) and the .cfg problems' meshes (assimp).
target_link_libraries(arcnav_benchmark_core PUBLIC arcnav::common arcnav_abstract_problems arcnav_benchmark_planners
    bitstar2::bitstar2 arcnav::ompl fcl)
if(TARGET arcnav_map_problems)
    target_link_libraries(arcnav_benchmark_core PRIVATE arcnav_map_problems)
    target_compile_definitions(arcnav_benchmark_core PRIVATE ARCNAV_HAVE_MAP_PROBLEMS)
endif()
target_compile_features(arcnav_benchmark_core PUBLIC cxx_std_17)
target_compile_options(arcnav_benchmark_core PRIVATE -Wall -Wextra)

add_executable(arcnav_benchmark src/main.cpp)
target_link_libraries(arcnav_benchmark PRIVATE arcnav_benchmark_core CLI11::CLI11)
target_compile_options(arcnav_benchmark PRIVATE -Wall -Wextra)

add_executable(arcnav_first_solution src/first_solution_main.cpp)
target_link_libraries(arcnav_first_solution PRIVATE arcnav_benchmark_core CLI11::CLI11)
target_compile_options(arcnav_first_solution PRIVATE -Wall -Wextra)
