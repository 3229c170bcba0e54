# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# arcnav_ekf: a robot_localization-style Extended Kalman Filter (15-D state) with YAML config and CSV I/O.
# Depends on arcnav::common (Eigen, yaml-cpp) only; knows nothing about the planner, the 3D-world layer or the simulator.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(arcnav_ekf STATIC
    src/Ekf.cpp
    src/Estimator.cpp
    src/Config.cpp
    src/SensorCsv.cpp
    src/OfflineFusion.cpp
    src/TrajectoryError.cpp
    src/GyroBias.cpp
    src/InputGuard.cpp)
add_library(arcnav::ekf ALIAS arcnav_ekf)
target_include_directories(arcnav_ekf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcnav_ekf PUBLIC arcnav::common Eigen3::Eigen)
target_compile_features(arcnav_ekf PUBLIC cxx_std_17)
target_compile_options(arcnav_ekf PRIVATE -Wall -Wextra)
set_target_properties(arcnav_ekf PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Command-line front end: config + CSV in, TUM trajectory out.
# With cairo it also draws the error against a ground truth as PNG.
find_package(CLI11 CONFIG QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
    pkg_check_modules(CAIRO QUIET IMPORTED_TARGET cairo)
endif()
if(CLI11_FOUND)
    add_executable(arcnav_ekf_fuse apps/ekf_fuse.cpp)
    target_link_libraries(arcnav_ekf_fuse PRIVATE arcnav_ekf CLI11::CLI11)
    target_compile_options(arcnav_ekf_fuse PRIVATE -Wall -Wextra)
    if(CAIRO_FOUND)
        target_sources(arcnav_ekf_fuse PRIVATE apps/TrajectoryPlot.cpp)
        target_link_libraries(arcnav_ekf_fuse PRIVATE PkgConfig::CAIRO)
        target_compile_definitions(arcnav_ekf_fuse PRIVATE ARCNAV_HAVE_CAIRO=1)
    endif()
endif()
