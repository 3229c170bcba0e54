# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# Wraps the installed OMPL behind one imported target, arcnav::ompl.
#  - OMPL >= 1.7 (and 2.x) export the imported target ompl::ompl.
#  - OMPL 1.5.2 (Debian 12) sets OMPL_INCLUDE_DIRS / OMPL_LIBRARIES only.
# Everything in this project links arcnav::ompl and never looks at the difference again.
if(TARGET arcnav::ompl)
    return()
endif()
# bitstar2Config.cmake finds the OMPL the library was built against before it includes this file.
if(NOT ompl_FOUND)
    find_package(ompl REQUIRED)
endif()
add_library(arcnav::ompl INTERFACE IMPORTED GLOBAL)
if(TARGET ompl::ompl)
    target_link_libraries(arcnav::ompl INTERFACE ompl::ompl)
else()
    target_include_directories(arcnav::ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
    target_link_libraries(arcnav::ompl INTERFACE ${OMPL_LIBRARIES})
endif()
message(STATUS "OMPL ${OMPL_VERSION} found")
