/*********************************************************************
 * Software License Agreement (BSD License)
 *
 *  Copyright (c) 2026, ARC Nav authors
 *  All rights reserved.
 *
 *  Redistribution and use in source and binary forms, with or without
 *  modification, are permitted provided that the following conditions
 *  are met:
 *
 *   * Redistributions of source code must retain the above copyright
 *     notice, this list of conditions and the following disclaimer.
 *   * Redistributions in binary form must reproduce the above
 *     copyright notice, this list of conditions and the following
 *     disclaimer in the documentation and/or other materials provided
 *     with the distribution.
 *   * Neither the name of the copyright holder nor the names of its
 *     contributors may be used to endorse or promote products derived
 *     from this software without specific prior written permission.
 *
 *  THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS
 *  "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT
 *  LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS
 *  FOR A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE
 *  COPYRIGHT OWNER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT,
 *  INCIDENTAL, SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING,
 *  BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES;
 *  LOSS OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER
 *  CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT
 *  LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN
 *  ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
 *  POSSIBILITY OF SUCH DAMAGE.
 *********************************************************************/

/* Authors: ARC Nav authors */

#ifndef ARCNAV_EKF_CONFIG_
#define ARCNAV_EKF_CONFIG_

#include "arcnav/ekf/Estimator.h"
#include "arcnav/ekf/State.h"

#include <string>
#include <vector>

namespace arcnav
{
    namespace ekf
    {
        /** \brief The kind of message a sensor produces (robot_localization: odomN / imuN). */
        enum class SensorType
        {
            Odometry, ///< body-frame twist (wheel odometry)
            Imu       ///< orientation, angular velocity, linear acceleration
        };

        /** \brief One sensor of the config (keys odomN, odomN_config, ... or imuN, imuN_config, ...). */
        struct SensorConfig
        {
            /** \brief "odom0", "imu1", ... */
            std::string name;
            /** \brief Odometry or Imu. */
            SensorType type = SensorType::Odometry;
            /** \brief The CSV file (key odomN / imuN, resolved relative to the config file); may be empty. */
            std::string path;
            /** \brief Which state variables to fuse (key <name>_config, 15 booleans). */
            UpdateMask mask{};
            /** \brief Gate for orientation (<name>_pose_rejection_threshold), in standard deviations. */
            double poseRejectionThreshold = NO_REJECTION;
            /** \brief Gate for linear/angular velocity (<name>_twist_rejection_threshold). */
            double twistRejectionThreshold = NO_REJECTION;
            /** \brief Gate for linear acceleration (<name>_linear_acceleration_rejection_threshold, IMU only). */
            double linearAccelerationRejectionThreshold = NO_REJECTION;
            /** \brief Subtract gravity from the accelerometer (<name>_remove_gravitational_acceleration, IMU only). */
            bool removeGravitationalAcceleration = false;
        };

        /** \brief The whole filter configuration, with robot_localization's key names and defaults. */
        struct EkfConfig
        {
            /** \brief Output rate of the pose trajectory [Hz] (key frequency, default 30). */
            double frequency = 30.0;
            /** \brief gravitational_acceleration [m/s^2] (default 9.80665). */
            double gravitationalAcceleration = 9.80665;
            /** \brief Filter settings: two_d_mode, smooth_lagged_data, history_length, initial_state,
                initial_estimate_covariance, process_noise_covariance. */
            FilterParams filter;
            /** \brief odom0, odom1, ..., imu0, imu1, ... in that order. */
            std::vector<SensorConfig> sensors;
            /** \brief Keys that were recognised but ignored (frames, ROS-only settings) or unknown. */
            std::vector<std::string> warnings;
            /** \brief The file it came from ("<string>" for parseConfig). */
            std::string source;
        };

        /** \brief Reads a YAML config file. Accepts robot_localization's ROS 2 layout
            (`node_name: {ros__parameters: {...}}`) as well as a flat map. Throws arcnav::Error. */
        EkfConfig loadConfig(const std::string &path);

        /** \brief Parses YAML text; \a sourceName is used in error messages and to resolve relative CSV paths
            (its directory). Throws arcnav::Error. */
        EkfConfig parseConfig(const std::string &yamlText, const std::string &sourceName = "<string>");
    } // namespace ekf
} // namespace arcnav

#endif
