# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# `arcnav`: the command line of the 3D-world layer (map, slice, plan, info). One file per subcommand.
if(NOT TARGET arcnav::world)
    return()
endif()
find_package(CLI11 REQUIRED)

file(GLOB ARCNAV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(arcnav_cli ${ARCNAV_CLI_SOURCES})
set_target_properties(arcnav_cli PROPERTIES OUTPUT_NAME arcnav)
target_link_libraries(arcnav_cli PRIVATE arcnav::world arcnav_nav arcnav_figures CLI11::CLI11)
target_compile_options(arcnav_cli PRIVATE -Wall -Wextra)

# Planners by name from the project's registry (2BIT* is the default).
target_link_libraries(arcnav_cli PRIVATE arcnav::planners)
install(TARGETS arcnav_cli RUNTIME DESTINATION bin)
