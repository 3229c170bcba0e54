# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# arcnav::world - the OctoMap 3D-world layer: bodies, state spaces, validity checking (FCL exact,
# dynamicEDT3D distance-field fast), motion validation, mapping, map I/O and 2D slices.
find_package(octomap REQUIRED)
find_package(dynamicEDT3D REQUIRED)
find_package(fcl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)

file(GLOB ARCNAV_WORLD_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/world/*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/mapping/*.cpp)

add_library(arcnav_world ${ARCNAV_WORLD_SOURCES})
add_library(arcnav::world ALIAS arcnav_world)
target_include_directories(arcnav_world PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_include_directories(arcnav_world SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS} ${DYNAMICEDT3D_INCLUDE_DIRS})
target_link_libraries(arcnav_world
    PUBLIC arcnav::common arcnav::ompl ${OCTOMAP_LIBRARIES} ${DYNAMICEDT3D_LIBRARIES} fcl Eigen3::Eigen
    PRIVATE ZLIB::ZLIB BZip2::BZip2)
target_compile_features(arcnav_world PUBLIC cxx_std_17)
target_compile_options(arcnav_world PRIVATE -Wall -Wextra)
set_target_properties(arcnav_world PROPERTIES POSITION_INDEPENDENT_CODE ON)
