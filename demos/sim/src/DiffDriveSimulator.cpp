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

#include "arcnav/sim/DiffDriveSimulator.h"

#include <algorithm>
#include <cmath>

namespace arcnav
{
    namespace sim
    {
        namespace
        {
            double clamp(double v, double limit)
            {
                return std::max(-limit, std::min(limit, v));
            }

            double approach(double current, double target, double maxStep)
            {
                return current + clamp(target - current, maxStep);
            }

            Eigen::Quaterniond fromRollPitchYaw(double roll, double pitch, double yaw)
            {
                return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
            }
        } // namespace

        DiffDriveSimulator::DiffDriveSimulator(const DiffDriveParams &robot, const OdometryParams &odometry,
                                               const ImuParams &imu, const Pose2 &start, std::uint32_t seed)
            : robot_(robot), odometryParams_(odometry), imuParams_(imu), rng_(seed), pose_(start)
        {
            for (int i = 0; i < 3; ++i)
            {
                gyroBias_(i) = imuParams_.gyroBiasStddev * normal_(rng_);
                accelBias_(i) = imuParams_.accelBiasStddev * normal_(rng_);
            }
            nextOdometryTime_ = 1.0 / odometryParams_.rate;
            nextImuTime_ = 1.0 / imuParams_.rate;
            groundTruth_.push_back({0.0, Eigen::Vector3d(pose_.x, pose_.y, 0.0), fromRollPitchYaw(0, 0, pose_.yaw)});
        }

        Eigen::Isometry3d DiffDriveSimulator::T_world_base() const
        {
            Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
            T.linear() = Eigen::AngleAxisd(pose_.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            T.translation() = Eigen::Vector3d(pose_.x, pose_.y, 0.0);
            return T;
        }

        void DiffDriveSimulator::advance(double duration, const VelocityCommand &command)
        {
            const double dt = 1.0 / robot_.physicsRate;
            const long steps = std::lround(duration * robot_.physicsRate);
            for (long i = 0; i < steps; ++i)
                physicsStep(dt, command);
        }

        void DiffDriveSimulator::physicsStep(double dt, const VelocityCommand &command)
        {
            // The motor controller ramps the nominal body velocity within the limits and turns it into wheel
            // speeds with the nominal geometry.
            const double vTarget = clamp(command.v, robot_.maxLinearSpeed);
            const double wTarget = clamp(command.w, robot_.maxAngularSpeed);
            commandV_ = approach(commandV_, vTarget, robot_.maxLinearAcceleration * dt);
            commandW_ = approach(commandW_, wTarget, robot_.maxAngularAcceleration * dt);
            const double r = robot_.wheelRadius, b = robot_.trackWidth;
            const double wheelSpeedLeft = (commandV_ - 0.5 * commandW_ * b) / r;
            const double wheelSpeedRight = (commandV_ + 0.5 * commandW_ * b) / r;

            // The body moves by the true geometry.
            const double rLeft = r * (1.0 + robot_.leftWheelRadiusError);
            const double rRight = r * (1.0 + robot_.rightWheelRadiusError);
            const double bTrue = b * (1.0 + robot_.trackWidthError);
            const double vNew = 0.5 * (wheelSpeedRight * rRight + wheelSpeedLeft * rLeft);
            const double wNew = (wheelSpeedRight * rRight - wheelSpeedLeft * rLeft) / bTrue;
            const double aForward = (vNew - v_) / dt;
            v_ = vNew;
            w_ = wNew;

            // Exact integration of a constant-twist arc over dt.
            const double yaw0 = pose_.yaw, dYaw = w_ * dt;
            if (std::abs(dYaw) > 1e-9)
            {
                pose_.x += v_ / w_ * (std::sin(yaw0 + dYaw) - std::sin(yaw0));
                pose_.y += -v_ / w_ * (std::cos(yaw0 + dYaw) - std::cos(yaw0));
            }
            else
            {
                pose_.x += v_ * dt * std::cos(yaw0 + 0.5 * dYaw);
                pose_.y += v_ * dt * std::sin(yaw0 + 0.5 * dYaw);
            }
            pose_.yaw = std::atan2(std::sin(yaw0 + dYaw), std::cos(yaw0 + dYaw));
            wheelLeft_ += wheelSpeedLeft * dt;
            wheelRight_ += wheelSpeedRight * dt;

            ++steps_;
            time_ = static_cast<double>(steps_) / robot_.physicsRate;
            if (time_ >= nextImuTime_ - 1e-9)
            {
                emitImu(aForward);
                nextImuTime_ = static_cast<double>(++imuCount_ + 1) / imuParams_.rate;
            }
            if (time_ >= nextOdometryTime_ - 1e-9)
            {
                emitOdometry();
                nextOdometryTime_ = static_cast<double>(++odometryCount_ + 1) / odometryParams_.rate;
            }
        }

        void DiffDriveSimulator::emitOdometry()
        {
            const double ticksPerRadian = robot_.encoderTicksPerRevolution / (2.0 * M_PI);
            const long ticksLeft = static_cast<long>(std::floor(wheelLeft_ * ticksPerRadian));
            const long ticksRight = static_cast<long>(std::floor(wheelRight_ * ticksPerRadian));
            const double period = time_ - lastOdometryTime_;
            const double speedLeft =
                (ticksLeft - ticksLeft_) / ticksPerRadian / period + odometryParams_.wheelSpeedNoise * normal_(rng_);
            const double speedRight =
                (ticksRight - ticksRight_) / ticksPerRadian / period + odometryParams_.wheelSpeedNoise * normal_(rng_);
            ticksLeft_ = ticksLeft;
            ticksRight_ = ticksRight;
            lastOdometryTime_ = time_;

            // Odometry only knows the nominal geometry.
            const double r = robot_.wheelRadius, b = robot_.trackWidth;
            OdometryTwist m;
            m.t = time_;
            m.v_base = Eigen::Vector3d(0.5 * r * (speedRight + speedLeft), 0.0, 0.0);
            m.w_base = Eigen::Vector3d(0.0, 0.0, r * (speedRight - speedLeft) / b + odometryParams_.yawRateBias);
            const double vl = odometryParams_.reportedLinearStddev, va = odometryParams_.reportedAngularStddev;
            m.variance << vl * vl, vl * vl, vl * vl, va * va, va * va, va * va;
            odometry_.push_back(m);
        }

        void DiffDriveSimulator::emitImu(double aForward)
        {
            const double period = 1.0 / imuParams_.rate;
            for (int i = 0; i < 3; ++i)
            {
                gyroBias_(i) += imuParams_.gyroBiasRandomWalk * std::sqrt(period) * normal_(rng_);
                accelBias_(i) += imuParams_.accelBiasRandomWalk * std::sqrt(period) * normal_(rng_);
            }
            if (!imuParams_.absoluteYaw)
                yawDrift_ += gyroBias_.z() * period;

            ImuSample m;
            m.t = time_;
            const Eigen::Vector3d w_true(0.0, 0.0, w_);
            // Specific force on flat ground: forward and centripetal acceleration, plus gravity's reaction.
            const Eigen::Vector3d f_true(aForward, v_ * w_, imuParams_.gravity);
            for (int i = 0; i < 3; ++i)
            {
                m.w_imu(i) = w_true(i) + gyroBias_(i) + imuParams_.gyroNoiseStddev * normal_(rng_);
                m.a_imu(i) = f_true(i) + accelBias_(i) + imuParams_.accelNoiseStddev * normal_(rng_);
            }
            const double sigma = imuParams_.orientationNoiseStddev;
            m.q_world_imu = fromRollPitchYaw(sigma * normal_(rng_), sigma * normal_(rng_),
                                             pose_.yaw + yawDrift_ + sigma * normal_(rng_));
            const double so = imuParams_.reportedOrientationStddev, sg = imuParams_.reportedGyroStddev,
                         sa = imuParams_.reportedAccelStddev;
            m.varOrientation = Eigen::Vector3d::Constant(so * so);
            m.varAngularVelocity = Eigen::Vector3d::Constant(sg * sg);
            m.varLinearAcceleration = Eigen::Vector3d::Constant(sa * sa);
            imu_.push_back(m);

            groundTruth_.push_back({time_, Eigen::Vector3d(pose_.x, pose_.y, 0.0), fromRollPitchYaw(0, 0, pose_.yaw)});
        }

        std::vector<OdometryTwist> DiffDriveSimulator::takeOdometry()
        {
            std::vector<OdometryTwist> out;
            out.swap(odometry_);
            return out;
        }

        std::vector<ImuSample> DiffDriveSimulator::takeImu()
        {
            std::vector<ImuSample> out;
            out.swap(imu_);
            return out;
        }
    } // namespace sim
} // namespace arcnav
