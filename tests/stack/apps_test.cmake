# Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
# End-to-end check of the two command-line tools: record a simulated drive, fuse it, compare with ground truth;
# a bad config must fail with a message naming the file and the field.
# Called by ctest with -DRECORD=... -DFUSE=... -DOUT=...
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${RECORD} --world lab -o ${OUT} --laps 1 --depth-period 5 --odom-yaw-rate-bias 0.03
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "arcnav_sim_record failed (${rc}): ${err}")
endif()
foreach(f odom.csv imu.csv ground_truth.tum ekf.yaml depth_0000.png depth_0000_mm.png)
    if(NOT EXISTS ${OUT}/${f})
        message(FATAL_ERROR "arcnav_sim_record did not write ${f}")
    endif()
endforeach()

execute_process(COMMAND ${FUSE} ${OUT}/ekf.yaml -o ${OUT}/ekf.tum --truth ${OUT}/ground_truth.tum
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "arcnav_ekf_fuse failed (${rc}): ${err}")
endif()
if(NOT out MATCHES "position RMSE ([0-9.e-]+) m")
    message(FATAL_ERROR "arcnav_ekf_fuse printed no RMSE: ${out}")
endif()
set(rmse ${CMAKE_MATCH_1})
if(rmse GREATER 0.3)
    message(FATAL_ERROR "EKF position RMSE ${rmse} m on one lab lap, expected < 0.3 m")
endif()
message(STATUS "one lab lap: EKF position RMSE ${rmse} m")

file(WRITE ${OUT}/bad.yaml "frequency: 30\nimu0_config: [true, false]\n")
execute_process(COMMAND ${FUSE} ${OUT}/bad.yaml RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT err MATCHES "bad.yaml:[0-9]+: imu0_config: expected a list of 15 booleans")
    message(FATAL_ERROR "a bad config gave exit code ${rc} and: ${err}")
endif()
