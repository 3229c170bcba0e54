# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# find_package(vamp) against the prefix OMPL 2.0.2 installs with OMPL_BUILD_VAMP=ON:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=$PREFIX && cmake --build build
# Configuring fails ("Expected target vamp::vamp not found!"); once it passes, building fails while the headers VAMP
# includes (pdqsort.h, nigh/) are not installed.
cmake_minimum_required(VERSION 3.16)
project(vamp_package_repro CXX)
find_package(ompl REQUIRED)
find_package(vamp REQUIRED)
add_executable(repro repro.cpp)
target_link_libraries(repro PRIVATE ompl::ompl vamp::vamp)
