# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# The MotionBenchMaker benchmark (see doc/benchmarks.md and build.sh here).
#  - arcnav_mbm_core: options, problem file, runs, OMPL logs; no collision checker (the tests give it one).
#  - arcnav_mbm: VAMP's Panda; built only against an OMPL 2.x installed with VAMP (OMPL_BUILD_VAMP=ON), which
#    ships the ompl/vamp headers and VAMP's CMake package.
find_package(CLI11 REQUIRED)

add_library(arcnav_mbm_core STATIC src/Mbm.cpp)
target_include_directories(arcnav_mbm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcnav_mbm_core PUBLIC arcnav::common arcnav::planners arcnav::ompl PRIVATE CLI11::CLI11)
target_compile_features(arcnav_mbm_core PUBLIC cxx_std_17)
target_compile_options(arcnav_mbm_core PRIVATE -Wall -Wextra)

find_package(vamp CONFIG QUIET)
set(_ompl_includes ${OMPL_INCLUDE_DIRS})
if(TARGET ompl::ompl)
    get_target_property(_ompl_target_includes ompl::ompl INTERFACE_INCLUDE_DIRECTORIES)
    list(APPEND _ompl_includes ${_ompl_target_includes})
endif()
find_path(ARCNAV_OMPL_VAMP_INCLUDE ompl/vamp/VampStateSpace.h HINTS ${_ompl_includes} NO_DEFAULT_PATH)
if(vamp_FOUND AND ARCNAV_OMPL_VAMP_INCLUDE)
    add_executable(arcnav_mbm src/main.cpp)
    target_link_libraries(arcnav_mbm PRIVATE arcnav_mbm_core vamp::vamp)
    target_compile_options(arcnav_mbm PRIVATE -Wall -Wextra)
    message(STATUS "benchmarks/mbm: arcnav_mbm with VAMP ${vamp_VERSION}")
else()
    message(STATUS "benchmarks/mbm: the linked OMPL has no VAMP (OMPL 2.x with OMPL_BUILD_VAMP=ON); arcnav_mbm "
                   "is not built")
endif()
