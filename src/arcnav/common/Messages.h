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

#ifndef ARCNAV_COMMON_MESSAGES_
#define ARCNAV_COMMON_MESSAGES_

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace arcnav
{
    /** \brief A planar pose: position [m] and heading [rad] in the world (map/odom) frame. */
    struct Pose2
    {
        double x = 0.0;   ///< [m]
        double y = 0.0;   ///< [m]
        double yaw = 0.0; ///< [rad]
    };

    /** \brief A planar velocity command (geometry_msgs/Twist, planar part). */
    struct VelocityCommand
    {
        double v = 0.0; ///< forward speed [m/s]
        double w = 0.0; ///< yaw rate [rad/s]
    };

    /** \brief A time-stamped 3D pose of the robot's base in the world: a line of a TUM trajectory. */
    struct StampedPose
    {
        double t = 0.0;                                                   ///< time stamp [s]
        Eigen::Vector3d p_world_base = Eigen::Vector3d::Zero();           ///< position [m]
        Eigen::Quaterniond q_world_base = Eigen::Quaterniond::Identity(); ///< orientation
    };

    /** \brief A wheel-odometry twist message (nav_msgs/Odometry's twist, body frame) with the diagonal of its
        covariance: what the simulator publishes and the EKF fuses.

        As a CSV file (ekf::readOdometryCsv; header line required, in this order):
        `t,vx,vy,vz,wx,wy,wz,var_vx,var_vy,var_vz,var_wx,var_wy,var_wz` — seconds, m/s, rad/s and their
        variances. */
    struct OdometryTwist
    {
        double t = 0.0;                                   ///< time stamp [s]
        Eigen::Vector3d v_base = Eigen::Vector3d::Zero(); ///< linear velocity [m/s]
        Eigen::Vector3d w_base = Eigen::Vector3d::Zero(); ///< angular velocity [rad/s]
        Eigen::Matrix<double, 6, 1> variance = Eigen::Matrix<double, 6, 1>::Constant(1e-3); ///< vx vy vz wx wy wz
    };

    /** \brief An IMU message (sensor_msgs/Imu), the IMU frame aligned with the body frame: what the simulator
        publishes and the EKF fuses.

        As a CSV file (ekf::readImuCsv; header line required, in this order):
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
        /** \brief False when the orientation is absent (var_roll < 0). */
        bool hasOrientation() const
        {
            return varOrientation(0) >= 0.0;
        }
    };

    /** \brief A planar laser scan (sensor_msgs/LaserScan): ranges [m] of beams at angleMin + i * angleIncrement
        [rad] in the sensor's frame (x forward, counter-clockwise); a beam without a return within range is +inf
        (REP 117). */
    struct LaserScan
    {
        double t = 0.0;              ///< time stamp [s]
        double angleMin = 0.0;       ///< first beam's angle [rad]
        double angleIncrement = 0.0; ///< [rad]
        double rangeMin = 0.0;       ///< returns nearer than this are not reported [m]
        double rangeMax = 0.0;       ///< [m]
        std::vector<float> ranges;   ///< one per beam [m]
    };

    /** \brief Dead reckoning: \e pose moved by the planar part of \e twist over \e dt seconds, at the midpoint
        heading (what wheel odometry alone reports). */
    inline Pose2 deadReckon(Pose2 pose, const OdometryTwist &twist, double dt)
    {
        pose.yaw += 0.5 * twist.w_base.z() * dt;
        pose.x += twist.v_base.x() * dt * std::cos(pose.yaw);
        pose.y += twist.v_base.x() * dt * std::sin(pose.yaw);
        pose.yaw += 0.5 * twist.w_base.z() * dt;
        return pose;
    }
} // namespace arcnav

#endif
