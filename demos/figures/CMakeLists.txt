# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# arcnav_figures: titles, legends and scale bars for the pictures the demos and the CLI write (cairo).
if(NOT TARGET arcnav::world)
    return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(arcnav_figures STATIC src/Caption.cpp)
add_library(arcnav::figures ALIAS arcnav_figures)
target_include_directories(arcnav_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcnav_figures PUBLIC arcnav::world PRIVATE PkgConfig::CAIRO)
target_compile_features(arcnav_figures PUBLIC cxx_std_17)
target_compile_options(arcnav_figures PRIVATE -Wall -Wextra)
set_target_properties(arcnav_figures PROPERTIES POSITION_INDEPENDENT_CODE ON)
