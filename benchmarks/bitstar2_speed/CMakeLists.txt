# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# bitstar2_speed: the speed benchmark of 2BIT* against RRTConnect and BIT* on ompl::tools::Benchmark.
#   bitstar2_speed [--runs N] [--time T] [--out DIR] [--seed S]
# The abstract problems are a sibling folder without a parent CMakeLists.txt of their own: add them here.
if(NOT TARGET arcnav_abstract_problems)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../problems/abstract ${PROJECT_BINARY_DIR}/benchmarks/problems/abstract)
endif()

add_executable(bitstar2_speed main.cpp)
target_link_libraries(bitstar2_speed PRIVATE bitstar2::bitstar2 arcnav_abstract_problems arcnav::common)
target_compile_options(bitstar2_speed PRIVATE -Wall -Wextra)
target_include_directories(bitstar2_speed PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../runner/include) # Allocator.h (header only)
