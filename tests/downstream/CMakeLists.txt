# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# A minimal downstream project: finds the installed 2BIT* package and links its one target. Not part of the main
# build; tests/downstream/run.sh configures it against an installed prefix (ctest: bitstar2_downstream_find_package).
#
# tests/CMakeLists.txt adds every sub-folder that has a CMakeLists.txt; this project must stay outside the main
# build (it needs the installed package), so it does nothing when it is not the top-level project.
if(DEFINED PROJECT_NAME AND NOT CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
    return()
endif()
cmake_minimum_required(VERSION 3.16)
project(bitstar2_downstream LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# ON: find an OMPL first, as a project that uses OMPL itself would; bitstar2 must then refuse any OMPL other than
# the one it was built against (run.sh provokes it with a fake OMPL earlier on CMAKE_PREFIX_PATH).
option(DOWNSTREAM_FIND_OMPL_FIRST "Find OMPL before bitstar2" OFF)
if(DOWNSTREAM_FIND_OMPL_FIRST)
    find_package(ompl REQUIRED)
endif()
find_package(bitstar2 REQUIRED)

add_executable(app main.cpp)
target_link_libraries(app PRIVATE bitstar2::bitstar2)
