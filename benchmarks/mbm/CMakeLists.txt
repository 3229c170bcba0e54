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

# VAMP is header-only here: OMPL installs its headers beside its own (include/ompl-2.0/vamp). VAMP's installed CMake
# package is not used: it refers to targets and headers it does not install (vamp::vamp, nigh, pdqsort), so the
# folders holding pdqsort.h and nigh/ come from ARCNAV_MBM_VAMP_DEPENDENCIES (build.sh passes those of the OMPL build).
set(_ompl_includes ${OMPL_INCLUDE_DIRS})
if(TARGET ompl::ompl)
    get_target_property(_ompl_target_includes ompl::ompl INTERFACE_INCLUDE_DIRECTORIES)
    list(APPEND _ompl_includes ${_ompl_target_includes})
endif()
find_path(ARCNAV_OMPL_VAMP_INCLUDE NAMES ompl/vamp/VampStateSpace.h vamp/robots/panda.hh HINTS ${_ompl_includes}
          NO_DEFAULT_PATH)
set(ARCNAV_MBM_SIMD_FLAGS "-march=native" CACHE STRING "Compiler flags of arcnav_mbm's SIMD collision checks")
if(ARCNAV_OMPL_VAMP_INCLUDE AND EXISTS "${ARCNAV_OMPL_VAMP_INCLUDE}/vamp/robots/panda.hh")
    find_package(Eigen3 REQUIRED NO_MODULE)
    set(ARCNAV_MBM_VAMP_DEPENDENCIES "" CACHE STRING "Folders with VAMP's header dependencies (pdqsort.h, nigh/)")
    find_path(ARCNAV_PDQSORT_INCLUDE pdqsort.h HINTS ${ARCNAV_MBM_VAMP_DEPENDENCIES})
    find_path(ARCNAV_NIGH_INCLUDE nigh/kdtree_batch.hpp HINTS ${ARCNAV_MBM_VAMP_DEPENDENCIES})
    if(NOT ARCNAV_PDQSORT_INCLUDE OR NOT ARCNAV_NIGH_INCLUDE)
        message(FATAL_ERROR "benchmarks/mbm: VAMP's headers need pdqsort.h and nigh/: give their folders in "
                            "ARCNAV_MBM_VAMP_DEPENDENCIES (benchmarks/mbm/build.sh does)")
    endif()
    add_executable(arcnav_mbm src/main.cpp)
    target_include_directories(arcnav_mbm SYSTEM PRIVATE ${ARCNAV_PDQSORT_INCLUDE} ${ARCNAV_NIGH_INCLUDE})
    target_link_libraries(arcnav_mbm PRIVATE arcnav_mbm_core Eigen3::Eigen)
    separate_arguments(_simd UNIX_COMMAND "${ARCNAV_MBM_SIMD_FLAGS}")
    target_compile_options(arcnav_mbm PRIVATE -Wall -Wextra ${_simd})
    message(STATUS "benchmarks/mbm: arcnav_mbm with VAMP from ${ARCNAV_OMPL_VAMP_INCLUDE}")
else()
    message(STATUS "benchmarks/mbm: the linked OMPL has no VAMP (OMPL 2.x with OMPL_BUILD_VAMP=ON); arcnav_mbm "
                   "is not built")
endif()
