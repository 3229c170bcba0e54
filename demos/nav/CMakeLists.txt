# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# arcnav_nav: the navigation stack's orchestration (when to map, plan, smooth, follow, wait, replan) and the two
# experiments behind `arcnav demo` and `arcnav compare-2d`. Built on the 3D-world layer, 2BIT*, the simulator, the
# EKF, the controller and (when built) the smoother.
# demos/sim and demos/smoother come after this folder in the parent's (alphabetical) order, so they are checked by
# folder and component filter here and by generator expressions below.
if(NOT TARGET arcnav::world OR NOT TARGET arcnav::planners OR NOT TARGET arcnav_ekf OR NOT TARGET arcnav_control
   OR NOT TARGET arcnav_figures
   OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../sim/CMakeLists.txt OR NOT "sim" MATCHES "${ARCNAV_COMPONENTS}")
    message(STATUS "demos/nav: needs arcnav_world, arcnav_planners, arcnav_sim, arcnav_ekf, arcnav_control and arcnav_figures; skipping")
    return()
endif()

# The demo's phases (DemoSetup, MappingPhase, LegPlanner, PathFollowing, DemoStatistics, DemoOutputs), and the
# robot and its parts they share with compare-2d and the aerial variant.
add_library(arcnav_nav STATIC
    src/Navigator.cpp
    src/DemoSetup.cpp
    src/DecisionLog.cpp
    src/MappingPhase.cpp
    src/LegPlanner.cpp
    src/PlanAndSmooth.cpp
    src/Waypoints.cpp
    src/PersonCrossing.cpp
    src/PathFollowing.cpp
    src/WorldContact.cpp
    src/Safety.cpp
    src/DemoStatistics.cpp
    src/DemoOutputs.cpp
    src/Robot.cpp
    src/EkfTracker.cpp
    src/MappingDrive.cpp
    src/Planning.cpp
    src/Bands.cpp
    src/Paths.cpp
    src/SimWorlds.cpp
    src/Format.cpp
    src/Compare2d.cpp
    src/Aerial.cpp
    src/Plots.cpp
    src/SensorFaults.cpp
    src/DriveFrames.cpp)
add_library(arcnav::nav ALIAS arcnav_nav)
target_include_directories(arcnav_nav PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcnav_nav PUBLIC arcnav::world arcnav_sim arcnav_ekf arcnav_control
    PRIVATE arcnav::planners arcnav::figures)
# Without the smoother (no CHOLMOD, or filtered out) the demo follows the planner's path and says so.
target_link_libraries(arcnav_nav PRIVATE $<$<TARGET_EXISTS:arcnav_smoother>:arcnav_smoother>)
target_compile_definitions(arcnav_nav PRIVATE $<$<TARGET_EXISTS:arcnav_smoother>:ARCNAV_NAV_HAVE_SMOOTHER=1>)
target_compile_features(arcnav_nav PUBLIC cxx_std_17)
target_compile_options(arcnav_nav PRIVATE -Wall -Wextra)
