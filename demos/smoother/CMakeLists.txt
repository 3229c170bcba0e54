# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# arcnav_smoother: a sparse least-squares path smoother solved with CHOLMOD (SuiteSparse), re-validated with the
# exact checker. Depends on Eigen and CHOLMOD only; the distance field and the checker come in as functions.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_library(CHOLMOD_LIBRARY cholmod)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
if(NOT CHOLMOD_LIBRARY OR NOT CHOLMOD_INCLUDE_DIR)
    message(WARNING "demos/smoother: CHOLMOD not found (install libsuitesparse-dev); skipping arcnav_smoother")
    return()
endif()

add_library(arcnav_smoother STATIC
    src/PathSmoother.cpp
    src/DistanceGrid2D.cpp)
add_library(arcnav::smoother ALIAS arcnav_smoother)
target_include_directories(arcnav_smoother PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(arcnav_smoother PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(arcnav_smoother PUBLIC arcnav::common Eigen3::Eigen PRIVATE ${CHOLMOD_LIBRARY})
target_compile_features(arcnav_smoother PUBLIC cxx_std_17)
target_compile_options(arcnav_smoother PRIVATE -Wall -Wextra)
set_target_properties(arcnav_smoother PROPERTIES POSITION_INDEPENDENT_CODE ON)
