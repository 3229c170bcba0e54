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

#ifndef ARCNAV_EKF_SENSOR_CSV_
#define ARCNAV_EKF_SENSOR_CSV_

#include "arcnav/common/Messages.h"
#include "arcnav/common/Tum.h"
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
        /** \brief Reads an odometry CSV file; throws arcnav::Error naming file, line and column. Time stamps must not
            decrease. */
        std::vector<OdometryTwist> readOdometryCsv(const std::string &path);
        /** \brief Writes an odometry CSV file (with header). Throws arcnav::Error when it cannot be written. */
        void writeOdometryCsv(const std::string &path, const std::vector<OdometryTwist> &messages);

        /** \brief Reads an IMU CSV file; throws arcnav::Error. */
        std::vector<ImuSample> readImuCsv(const std::string &path);
        /** \brief Writes an IMU CSV file (with header). */
        void writeImuCsv(const std::string &path, const std::vector<ImuSample> &messages);

        /** \brief The pose part of a filter state as a stamped pose. */
        StampedPose toStampedPose(double t, const StateVector &state);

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
