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

#ifndef ARCNAV_SIM_DIFF_DRIVE_SIMULATOR_
#define ARCNAV_SIM_DIFF_DRIVE_SIMULATOR_

#include "arcnav/common/Messages.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <vector>

namespace arcnav
{
    namespace sim
    {
        /** \brief The robot: nominal geometry (what odometry assumes), the true deviations from it, limits, body. */
        struct DiffDriveParams
        {
            double wheelRadius = 0.08;            ///< nominal wheel radius [m]
            double trackWidth = 0.40;             ///< nominal distance between the wheels [m]
            double leftWheelRadiusError = 0.0;    ///< true left radius = nominal * (1 + this)
            double rightWheelRadiusError = 0.0;   ///< true right radius = nominal * (1 + this)
            double trackWidthError = 0.0;         ///< true track = nominal * (1 + this)
            int encoderTicksPerRevolution = 4096; ///< encoder resolution
            double maxLinearSpeed = 1.0;          ///< [m/s]
            double maxAngularSpeed = 2.0;         ///< [rad/s]
            double maxLinearAcceleration = 1.0;   ///< [m/s^2]
            double maxAngularAcceleration = 3.0;  ///< [rad/s^2]
            double bodyRadius = 0.30;             ///< footprint radius [m]
            double bodyHeight = 1.0;              ///< top of the robot [m]
            double physicsRate = 1000.0;          ///< integration rate [Hz]
        };

        /** \brief Wheel-odometry output: rate, noise and the variances it reports. */
        struct OdometryParams
        {
            double rate = 50.0;                  ///< [Hz]
            double wheelSpeedNoise = 0.05;       ///< white noise on each measured wheel speed [rad/s] (slip, jitter)
            double yawRateBias = 0.0;            ///< constant error added to the reported yaw rate [rad/s]
            double reportedLinearStddev = 0.02;  ///< stddev the message claims for vx, vy, vz [m/s]
            double reportedAngularStddev = 0.05; ///< stddev the message claims for wx, wy, wz [rad/s]
        };

        /** \brief IMU output (a 6-axis IMU with an attitude filter): rate, noise, bias, reported variances.
            Defaults are in the range of the BMI055 in a RealSense D455. */
        struct ImuParams
        {
            double rate = 200.0;                   ///< [Hz]
            double gyroNoiseStddev = 0.0035;       ///< white noise per sample [rad/s]
            double gyroBiasStddev = 0.002;         ///< initial bias, drawn per axis [rad/s]
            double gyroBiasRandomWalk = 2e-5;      ///< bias random walk [rad/s/sqrt(s)]
            double accelNoiseStddev = 0.02;        ///< white noise per sample [m/s^2]
            double accelBiasStddev = 0.05;         ///< initial bias per axis [m/s^2]
            double accelBiasRandomWalk = 2e-4;     ///< [m/s^2/sqrt(s)]
            double orientationNoiseStddev = 0.005; ///< white noise on the reported roll, pitch, yaw [rad]
            /** \brief If false the reported yaw drifts like integrated gyro bias (no magnetometer). */
            bool absoluteYaw = false;
            double gravity = 9.80665;                ///< [m/s^2]
            double reportedOrientationStddev = 0.01; ///< [rad]
            double reportedGyroStddev = 0.005;       ///< [rad/s]
            double reportedAccelStddev = 0.05;       ///< [m/s^2]
        };

        /** \brief Kinematic simulation of a differential-drive robot on the floor of a world: the motor controller
            tracks wheel speeds computed from the nominal geometry, the body moves by the true geometry, the
            encoders count ticks; odometry (from ticks) and IMU messages come out at their rates, and the ground
            truth is logged at the IMU rate. Deterministic for a given seed. */
        class DiffDriveSimulator
        {
        public:
            /** \brief A robot at \a start at time 0. */
            DiffDriveSimulator(const DiffDriveParams &robot = DiffDriveParams(),
                               const OdometryParams &odometry = OdometryParams(), const ImuParams &imu = ImuParams(),
                               const Pose2 &start = Pose2(), std::uint32_t seed = 1);

            /** \brief Simulates \a duration seconds holding the command (clamped to the limits, reached within the
                acceleration limits). */
            void advance(double duration, const VelocityCommand &command);

            /** \brief Simulation time [s]. */
            double time() const
            {
                return time_;
            }
            /** \brief True pose of base_link. */
            const Pose2 &pose() const
            {
                return pose_;
            }
            /** \brief True body velocity (v [m/s], w [rad/s]). */
            VelocityCommand velocity() const
            {
                return {v_, w_};
            }
            /** \brief The pose of base_link as a 3D transform (z = 0). */
            Eigen::Isometry3d T_world_base() const;

            /** \brief Odometry messages produced so far (removed from the simulator). */
            std::vector<OdometryTwist> takeOdometry();
            /** \brief IMU messages produced so far (removed from the simulator). */
            std::vector<ImuSample> takeImu();
            /** \brief Ground truth of base_link, one pose per IMU sample, since the start. */
            const std::vector<StampedPose> &groundTruth() const
            {
                return groundTruth_;
            }

            /** \brief The robot parameters. */
            const DiffDriveParams &robotParams() const
            {
                return robot_;
            }
            /** \brief The current true gyro bias [rad/s]. */
            const Eigen::Vector3d &gyroBias() const
            {
                return gyroBias_;
            }

        private:
            void physicsStep(double dt, const VelocityCommand &command);
            void emitOdometry();
            void emitImu(double a_forward);

            DiffDriveParams robot_;
            OdometryParams odometryParams_;
            ImuParams imuParams_;
            std::mt19937 rng_;
            std::normal_distribution<double> normal_{0.0, 1.0};

            double time_ = 0.0;
            Pose2 pose_;
            double v_ = 0.0, w_ = 0.0;               // true body velocity
            double commandV_ = 0.0, commandW_ = 0.0; // ramped command the wheels track
            long steps_ = 0, imuCount_ = 0, odometryCount_ = 0;
            double wheelLeft_ = 0.0, wheelRight_ = 0.0; // true wheel angles [rad]
            long ticksLeft_ = 0, ticksRight_ = 0;       // encoder counts at the last odometry sample
            double nextOdometryTime_ = 0.0, nextImuTime_ = 0.0;
            double lastOdometryTime_ = 0.0;
            Eigen::Vector3d gyroBias_ = Eigen::Vector3d::Zero();
            Eigen::Vector3d accelBias_ = Eigen::Vector3d::Zero();
            double yawDrift_ = 0.0;
            std::vector<OdometryTwist> odometry_;
            std::vector<ImuSample> imu_;
            std::vector<StampedPose> groundTruth_;
        };
    } // namespace sim
} // namespace arcnav

#endif
