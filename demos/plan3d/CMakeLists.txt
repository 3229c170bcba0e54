# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
add_executable(arcnav_plan3d plan3d.cpp)
target_link_libraries(arcnav_plan3d PRIVATE arcnav::planners arcnav::common)
install(TARGETS arcnav_plan3d RUNTIME DESTINATION bin)
