# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# arcnav_sim: YAML worlds of boxes, cylinders and meshes, a differential-drive robot with wheel encoders and an IMU,
# a ray-cast depth camera and a crossing person. Depends on arcnav::common (YAML fields, meshes, boxes, depth images,
# PNG files) and Eigen; the depth camera casts its rays on several threads.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

add_library(arcnav_sim STATIC
    src/World.cpp
    src/WorldYaml.cpp
    src/MeshFile.cpp
    src/BuiltinWorlds.cpp
    src/IndoorWorlds.cpp
    src/Person.cpp
    src/SafetyLidar.cpp
    src/DiffDriveSimulator.cpp
    src/DepthCamera.cpp
    src/DriveScript.cpp
    src/DepthPng.cpp)
add_library(arcnav::sim ALIAS arcnav_sim)
target_include_directories(arcnav_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcnav_sim PUBLIC arcnav::common Eigen3::Eigen PRIVATE Threads::Threads)
target_compile_features(arcnav_sim PUBLIC cxx_std_17)
target_compile_options(arcnav_sim PRIVATE -Wall -Wextra)
set_target_properties(arcnav_sim PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Records a simulated drive: odometry and IMU CSV (the EKF's input formats), ground truth TUM, depth PNGs.
find_package(CLI11 CONFIG QUIET)
if(CLI11_FOUND AND TARGET arcnav_ekf)
    add_executable(arcnav_sim_record apps/sim_record.cpp)
    # An app on two libraries: the sensor CSV formats are the EKF's, written by its own functions.
    target_link_libraries(arcnav_sim_record PRIVATE arcnav_sim arcnav_ekf CLI11::CLI11)
    target_compile_options(arcnav_sim_record PRIVATE -Wall -Wextra)
endif()
