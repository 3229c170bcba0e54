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

#include "arcnav/ekf/SensorCsv.h"

#include "arcnav/common/Error.h"
#include "arcnav/common/Table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace arcnav
{
    namespace ekf
    {
        namespace
        {
            const std::vector<std::string> ODOMETRY_COLUMNS = {
                "t", "vx", "vy", "vz", "wx", "wy", "wz", "var_vx", "var_vy", "var_vz", "var_wx", "var_wy", "var_wz"};
            const std::vector<std::string> IMU_COLUMNS = {
                "t",  "qx",       "qy",        "qz",      "qw",     "wx",     "wy",     "wz",     "ax",     "ay",
                "az", "var_roll", "var_pitch", "var_yaw", "var_wx", "var_wy", "var_wz", "var_ax", "var_ay", "var_az"};

            void requireVariance(const NumericTable &table, std::size_t row, const std::vector<std::string> &columns,
                                 std::size_t column)
            {
                if (table.rows()[row][column] < 0.0)
                    throw Error(table.where(row), columns[column], "expected a variance >= 0",
                                "'" + std::to_string(table.rows()[row][column]) + "'");
            }
        } // namespace

        Eigen::Vector3d rollPitchYaw(const Eigen::Quaterniond &q_in)
        {
            const Eigen::Quaterniond q = q_in.normalized();
            const double sinrCosp = 2.0 * (q.w() * q.x() + q.y() * q.z());
            const double cosrCosp = 1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y());
            const double sinp = std::max(-1.0, std::min(1.0, 2.0 * (q.w() * q.y() - q.z() * q.x())));
            const double sinyCosp = 2.0 * (q.w() * q.z() + q.x() * q.y());
            const double cosyCosp = 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z());
            return Eigen::Vector3d(std::atan2(sinrCosp, cosrCosp), std::asin(sinp), std::atan2(sinyCosp, cosyCosp));
        }

        Eigen::Quaterniond quaternionFromRollPitchYaw(double roll, double pitch, double yaw)
        {
            return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
        }

        std::vector<OdometryTwist> readOdometryCsv(const std::string &path)
        {
            const NumericTable table(path, ODOMETRY_COLUMNS, ',', true);
            std::vector<OdometryTwist> out;
            out.reserve(table.rows().size());
            for (std::size_t r = 0; r < table.rows().size(); ++r)
            {
                const std::vector<double> &row = table.rows()[r];
                for (std::size_t c = 7; c < 13; ++c)
                    requireVariance(table, r, ODOMETRY_COLUMNS, c);
                OdometryTwist m;
                m.t = row[0];
                m.v_base = Eigen::Vector3d(row[1], row[2], row[3]);
                m.w_base = Eigen::Vector3d(row[4], row[5], row[6]);
                for (int i = 0; i < 6; ++i)
                    m.variance(i) = row[7 + i];
                out.push_back(m);
            }
            return out;
        }

        void writeOdometryCsv(const std::string &path, const std::vector<OdometryTwist> &messages)
        {
            std::ofstream out = openForWriting(path);
            out << headerLine(ODOMETRY_COLUMNS, ',') << '\n';
            for (const OdometryTwist &m : messages)
            {
                out << m.t << ',' << m.v_base.x() << ',' << m.v_base.y() << ',' << m.v_base.z() << ',' << m.w_base.x()
                    << ',' << m.w_base.y() << ',' << m.w_base.z();
                for (int i = 0; i < 6; ++i)
                    out << ',' << m.variance(i);
                out << '\n';
            }
        }

        std::vector<ImuSample> readImuCsv(const std::string &path)
        {
            const NumericTable table(path, IMU_COLUMNS, ',', true);
            std::vector<ImuSample> out;
            out.reserve(table.rows().size());
            for (std::size_t r = 0; r < table.rows().size(); ++r)
            {
                const std::vector<double> &row = table.rows()[r];
                ImuSample m;
                m.t = row[0];
                m.varOrientation = Eigen::Vector3d(row[11], row[12], row[13]);
                if (m.hasOrientation())
                {
                    for (std::size_t c = 11; c < 14; ++c)
                        requireVariance(table, r, IMU_COLUMNS, c);
                    const Eigen::Quaterniond q(row[4], row[1], row[2], row[3]);
                    if (std::abs(q.norm() - 1.0) > 1e-3)
                        throw Error(table.where(r), "qx,qy,qz,qw", "expected a unit quaternion (norm 1 +- 1e-3)",
                                    "norm " + std::to_string(q.norm()));
                    m.q_world_imu = q.normalized();
                }
                m.w_imu = Eigen::Vector3d(row[5], row[6], row[7]);
                m.a_imu = Eigen::Vector3d(row[8], row[9], row[10]);
                for (std::size_t c = 14; c < 20; ++c)
                    requireVariance(table, r, IMU_COLUMNS, c);
                m.varAngularVelocity = Eigen::Vector3d(row[14], row[15], row[16]);
                m.varLinearAcceleration = Eigen::Vector3d(row[17], row[18], row[19]);
                out.push_back(m);
            }
            return out;
        }

        void writeImuCsv(const std::string &path, const std::vector<ImuSample> &messages)
        {
            std::ofstream out = openForWriting(path);
            out << headerLine(IMU_COLUMNS, ',') << '\n';
            for (const ImuSample &m : messages)
            {
                const Eigen::Quaterniond &q = m.q_world_imu;
                out << m.t << ',' << q.x() << ',' << q.y() << ',' << q.z() << ',' << q.w();
                for (int i = 0; i < 3; ++i)
                    out << ',' << m.w_imu(i);
                for (int i = 0; i < 3; ++i)
                    out << ',' << m.a_imu(i);
                for (int i = 0; i < 3; ++i)
                    out << ',' << m.varOrientation(i);
                for (int i = 0; i < 3; ++i)
                    out << ',' << m.varAngularVelocity(i);
                for (int i = 0; i < 3; ++i)
                    out << ',' << m.varLinearAcceleration(i);
                out << '\n';
            }
        }

        StampedPose toStampedPose(double t, const StateVector &state)
        {
            StampedPose p;
            p.t = t;
            p.p_world_base = state.segment<3>(X);
            p.q_world_base = quaternionFromRollPitchYaw(state(ROLL), state(PITCH), state(YAW));
            return p;
        }

        std::optional<Measurement> toMeasurement(const OdometryTwist &message, const SensorConfig &sensor,
                                                 bool twoDMode)
        {
            Measurement m;
            m.time = message.t;
            m.source = sensor.name + "_twist";
            m.rejectionThreshold = sensor.twistRejectionThreshold;
            m.covariance.setZero();
            bool any = false;
            for (int k = 0; k < 6; ++k)
            {
                const int i = VX + k;
                m.z(i) = k < 3 ? message.v_base(k) : message.w_base(k - 3);
                m.covariance(i, i) = message.variance(k);
                m.mask[i] = sensor.mask[i] && !(twoDMode && isThreeDOnly(i));
                any = any || m.mask[i];
            }
            if (!any)
                return std::nullopt;
            return m;
        }

        std::vector<Measurement> toMeasurements(const ImuSample &message, const SensorConfig &sensor, bool twoDMode,
                                                double gravity, const Eigen::Vector3d &fallbackRollPitchYaw)
        {
            std::vector<Measurement> out;
            auto group = [&](const char *suffix, int first, const Eigen::Vector3d &values,
                             const Eigen::Vector3d &variances, double threshold)
            {
                Measurement m;
                m.time = message.t;
                m.source = sensor.name + suffix;
                m.rejectionThreshold = threshold;
                m.covariance.setZero();
                bool any = false;
                for (int k = 0; k < 3; ++k)
                {
                    const int i = first + k;
                    m.z(i) = values(k);
                    m.covariance(i, i) = variances(k);
                    m.mask[i] = sensor.mask[i] && !(twoDMode && isThreeDOnly(i));
                    any = any || m.mask[i];
                }
                if (any)
                    out.push_back(m);
            };

            const Eigen::Vector3d rpy =
                message.hasOrientation() ? rollPitchYaw(message.q_world_imu) : fallbackRollPitchYaw;
            if (message.hasOrientation())
                group("_pose", ROLL, rpy, message.varOrientation, sensor.poseRejectionThreshold);
            group("_twist", VROLL, message.w_imu, message.varAngularVelocity, sensor.twistRejectionThreshold);

            Eigen::Vector3d a_base = message.a_imu;
            if (sensor.removeGravitationalAcceleration)
            {
                // An accelerometer at rest reads +g upwards: f = a - R^T g_world with g_world = (0, 0, -g).
                const Eigen::Matrix3d R_world_base =
                    quaternionFromRollPitchYaw(rpy(0), rpy(1), rpy(2)).toRotationMatrix();
                a_base -= R_world_base.transpose() * Eigen::Vector3d(0.0, 0.0, gravity);
            }
            group("_acceleration", AX, a_base, message.varLinearAcceleration,
                  sensor.linearAccelerationRejectionThreshold);
            return out;
        }
    } // namespace ekf
} // namespace arcnav
