# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# arcnav::common - the concepts every layer of the stack shares, on light dependencies only (no OMPL, no
# OctoMap): the error type, progress reporting, YAML field readers, poses and messages, paths, meshes and
# boxes, images and PNG files, the unknown-space policy.
# The mesh loader (assimp) and the PNG reader and writer (libpng) live here too, with those libraries PRIVATE: both
# are light Debian libraries that the simulator and the world layer link anyway, and no header here includes them,
# so one loader and one writer serve every layer without a heavy dependency.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
find_package(PNG REQUIRED)

file(GLOB ARCNAV_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(arcnav_common STATIC ${ARCNAV_COMMON_SOURCES})
add_library(arcnav::common ALIAS arcnav_common)
target_include_directories(arcnav_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../..>)
target_link_libraries(arcnav_common PUBLIC Eigen3::Eigen yaml-cpp PRIVATE assimp::assimp PNG::PNG)
target_compile_features(arcnav_common PUBLIC cxx_std_17)
target_compile_options(arcnav_common PRIVATE -Wall -Wextra)
set_target_properties(arcnav_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
