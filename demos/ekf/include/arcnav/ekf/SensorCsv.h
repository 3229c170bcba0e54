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

#ifndef ARCNAV_EKF_SENSORCSV_H
#define ARCNAV_EKF_SENSORCSV_H

#include "arcnav/ekf/Config.h"
#include "arcnav/ekf/Measurement.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace arcnav
{
    namespace ekf
    {
        /** \brief A wheel-odometry twist message (nav_msgs/Odometry's twist part), in the body frame.

            CSV columns (header line required, in this order):
            `t,vx,vy,vz,wx,wy,wz,var_vx,var_vy,var_vz,var_wx,var_wy,var_wz` — seconds, m/s, rad/s and their
            variances (the diagonal of the twist covariance). */
        struct OdometryTwist
        {
            double t = 0.0;                                   ///< time stamp [s]
            Eigen::Vector3d v_base = Eigen::Vector3d::Zero(); ///< linear velocity [m/s]
            Eigen::Vector3d w_base = Eigen::Vector3d::Zero(); ///< angular velocity [rad/s]
            Eigen::Matrix<double, 6, 1> variance = Eigen::Matrix<double, 6, 1>::Constant(1e-3); ///< vx..wz
        };

        /** \brief An IMU message (sensor_msgs/Imu), the IMU frame being aligned with the body frame.

            CSV columns (header line required, in this order):
            `t,qx,qy,qz,qw,wx,wy,wz,ax,ay,az,var_roll,var_pitch,var_yaw,var_wx,var_wy,var_wz,var_ax,var_ay,var_az` —
            orientation q_world_imu as a unit quaternion, angular velocity [rad/s], linear acceleration (specific
            force, i.e. including gravity as an accelerometer reports it) [m/s^2] and the diagonals of the three
            covariances. As in ROS, var_roll < 0 means "no orientation". */
        struct ImuSample
        {
            double t = 0.0;                                                          ///< time stamp [s]
            Eigen::Quaterniond q_world_imu = Eigen::Quaterniond::Identity();         ///< orientation
            Eigen::Vector3d w_imu = Eigen::Vector3d::Zero();                         ///< angular velocity [rad/s]
            Eigen::Vector3d a_imu = Eigen::Vector3d::Zero();                         ///< specific force [m/s^2]
            Eigen::Vector3d varOrientation = Eigen::Vector3d::Constant(1e-3);        ///< roll, pitch, yaw [rad^2]
            Eigen::Vector3d varAngularVelocity = Eigen::Vector3d::Constant(1e-4);    ///< [rad^2/s^2]
            Eigen::Vector3d varLinearAcceleration = Eigen::Vector3d::Constant(1e-2); ///< [m^2/s^4]
            /** \brief False when the orientation is absent (var_roll < 0 in the CSV). */
            bool hasOrientation() const
            {
                return varOrientation(0) >= 0.0;
            }
        };

        /** \brief A pose of a TUM trajectory file: `t x y z qx qy qz qw`. */
        struct TumPose
        {
            double t = 0.0;                                                   ///< time stamp [s]
            Eigen::Vector3d p_world_base = Eigen::Vector3d::Zero();           ///< position [m]
            Eigen::Quaterniond q_world_base = Eigen::Quaterniond::Identity(); ///< orientation
        };

        /** \brief Reads an odometry CSV file; throws arcnav::Error naming file, line and column. Time stamps must not
            decrease. */
        std::vector<OdometryTwist> readOdometryCsv(const std::string &path);
        /** \brief Writes an odometry CSV file (with header). Throws arcnav::Error when it cannot be written. */
        void writeOdometryCsv(const std::string &path, const std::vector<OdometryTwist> &messages);

        /** \brief Reads an IMU CSV file; throws arcnav::Error. */
        std::vector<ImuSample> readImuCsv(const std::string &path);
        /** \brief Writes an IMU CSV file (with header). */
        void writeImuCsv(const std::string &path, const std::vector<ImuSample> &messages);

        /** \brief Reads a TUM trajectory (space separated, '#' comments); throws arcnav::Error. */
        std::vector<TumPose> readTum(const std::string &path);
        /** \brief Writes a TUM trajectory. */
        void writeTum(const std::string &path, const std::vector<TumPose> &poses);

        /** \brief The pose part of a filter state as a TUM pose. */
        TumPose toTumPose(double t, const StateVector &state);

        /** \brief The twist group of an odometry message, masked by the sensor's config (2D-only fields dropped in
            2D mode). Returns nothing when the mask selects none of its fields. */
        std::optional<Measurement> toMeasurement(const OdometryTwist &message, const SensorConfig &sensor,
                                                 bool twoDMode);

        /** \brief The orientation, angular-velocity and acceleration groups of an IMU message, each with its own
            gate. Gravity is removed (if configured) with the message's orientation, or \a fallbackOrientation (e.g.
            the filter's roll/pitch/yaw) when the message has none. */
        std::vector<Measurement> toMeasurements(const ImuSample &message, const SensorConfig &sensor, bool twoDMode,
                                                double gravity, const Eigen::Vector3d &fallbackRollPitchYaw);

        /** \brief Roll, pitch, yaw (ZYX, as tf2 uses) of a quaternion. */
        Eigen::Vector3d rollPitchYaw(const Eigen::Quaterniond &q);
        /** \brief Quaternion of roll, pitch, yaw (ZYX). */
        Eigen::Quaterniond quaternionFromRollPitchYaw(double roll, double pitch, double yaw);
    } // namespace ekf
} // namespace arcnav

#endif
