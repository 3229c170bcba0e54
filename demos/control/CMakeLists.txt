# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# arcnav_control: path following for a differential-drive robot (regulated pure pursuit, Nav2-style).
# Depends on arcnav::common (Eigen, yaml-cpp) only; obstacles come in through a clearance callback.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(arcnav_control STATIC
    src/Path.cpp
    src/RegulatedPurePursuit.cpp
    src/ControllerConfig.cpp
    src/BlockageMonitor.cpp
    src/LocalObstacleGrid.cpp
    src/CollisionMonitor.cpp
    src/ObstacleTracker.cpp)
add_library(arcnav::control ALIAS arcnav_control)
target_include_directories(arcnav_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcnav_control PUBLIC arcnav::common Eigen3::Eigen)
target_compile_features(arcnav_control PUBLIC cxx_std_17)
target_compile_options(arcnav_control PRIVATE -Wall -Wextra)
set_target_properties(arcnav_control PROPERTIES POSITION_INDEPENDENT_CODE ON)
