# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# The 2BIT* planner library. The planner folder holds only OMPL-style sources (OMPL globs them,
# so does this file); the build and install rules live here, outside the folder.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(_planner_dir ${CMAKE_CURRENT_SOURCE_DIR}/ompl/geometric/planners/bitstar2)
file(GLOB_RECURSE BITSTAR2_SOURCES CONFIGURE_DEPENDS ${_planner_dir}/*.cpp)
file(GLOB_RECURSE BITSTAR2_HEADERS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${_planner_dir}/*.h)

add_library(bitstar2 ${BITSTAR2_SOURCES})
add_library(bitstar2::bitstar2 ALIAS bitstar2)
target_include_directories(bitstar2 PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/bitstar2>)
# OMPL is a build dependency here; consumers find it again through the package config.
target_link_libraries(bitstar2 PUBLIC $<BUILD_INTERFACE:arcnav::ompl>)
target_compile_features(bitstar2 PUBLIC cxx_std_17)
target_compile_options(bitstar2 PRIVATE -Wall -Wextra)
set_target_properties(bitstar2 PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME bitstar2)

install(TARGETS bitstar2 EXPORT bitstar2Targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(_h ${BITSTAR2_HEADERS})
    get_filename_component(_d ${_h} DIRECTORY)
    install(FILES ${_h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bitstar2/${_d})
endforeach()
install(EXPORT bitstar2Targets NAMESPACE bitstar2:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bitstar2)
# The package config pins the OMPL this library is built against (ABI-bound): its package directory and version.
get_filename_component(BITSTAR2_OMPL_DIR "${ompl_DIR}" REALPATH)
set(BITSTAR2_OMPL_VERSION "${ompl_VERSION}")
if(NOT BITSTAR2_OMPL_VERSION)
    set(BITSTAR2_OMPL_VERSION "${OMPL_VERSION}")
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bitstar2Config.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/bitstar2Config.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bitstar2)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/bitstar2ConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/bitstar2Config.cmake ${CMAKE_CURRENT_BINARY_DIR}/bitstar2ConfigVersion.cmake
    ${PROJECT_SOURCE_DIR}/cmake/OMPLTarget.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/bitstar2)

# The planner registry (src/arcnav/planners): every planner by name, for the CLI, the benchmark runner and the demos.
# It needs only OMPL and 2BIT*, not the 3D-world layer.
if(ARCNAV_BUILD_WORLD OR ARCNAV_BUILD_DEMOS OR ARCNAV_BUILD_BENCHMARKS)
    add_subdirectory(arcnav/common)
endif()

add_library(arcnav_planners STATIC ${CMAKE_CURRENT_SOURCE_DIR}/arcnav/planners/PlannerRegistry.cpp)
add_library(arcnav::planners ALIAS arcnav_planners)
target_include_directories(arcnav_planners PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(arcnav_planners PUBLIC bitstar2::bitstar2 $<BUILD_INTERFACE:arcnav::ompl>)
target_compile_features(arcnav_planners PUBLIC cxx_std_17)
target_compile_options(arcnav_planners PRIVATE -Wall -Wextra)
set_target_properties(arcnav_planners PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(ARCNAV_BUILD_WORLD AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/arcnav/CMakeLists.txt)
    add_subdirectory(arcnav)
endif()
