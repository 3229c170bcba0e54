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

// The gyro bias learned at standstill: from the simulator's biased IMU, only from still windows.
#include "arcnav/ekf/GyroBias.h"
#include "arcnav/sim/DiffDriveSimulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace arcnav;

namespace
{
    /** A simulated robot with a large gyro bias, its IMU samples run through the estimator. */
    struct BiasedRobot
    {
        sim::DiffDriveSimulator sim;
        ekf::GyroBiasEstimator estimator;
        Eigen::Vector3d correctedSum{Eigen::Vector3d::Zero()};
        std::size_t corrected{0};

        BiasedRobot() : sim(sim::DiffDriveParams(), sim::OdometryParams(), imuParams(), Pose2(), 3)
        {
            estimator.setStill(true, 0.0, true); // at rest at power-on
        }

        static sim::ImuParams imuParams()
        {
            sim::ImuParams p;
            p.gyroBiasStddev = 0.01;
            return p;
        }

        /** Commands \e command for \e duration seconds, as a robot's driver would: the estimator hears it first.
            The corrected rates from one second in (the robot has come to rest) are summed. */
        void drive(double duration, const VelocityCommand &command)
        {
            const double t0 = sim.time();
            estimator.setStill(command.v == 0.0 && command.w == 0.0, t0);
            sim.advance(duration, command);
            correctedSum.setZero();
            corrected = 0;
            for (const ImuSample &s : sim.takeImu())
            {
                const ImuSample c = estimator.correct(s);
                if (s.t < t0 + 1.0)
                    continue;
                correctedSum += c.w_imu;
                ++corrected;
            }
        }
    };
} // namespace

TEST(GyroBias, StillWindowsTeachTheBiasAndMotionDoesNot)
{
    BiasedRobot robot;
    const Eigen::Vector3d bias = robot.sim.gyroBias();
    ASSERT_GT(bias.cwiseAbs().maxCoeff(), 0.003); // the seed gives a bias worth learning

    // Nothing is learned while the window is open.
    robot.drive(3.0, {0.0, 0.0});
    EXPECT_EQ(robot.estimator.windowsUsed(), 0u);
    EXPECT_EQ(robot.estimator.bias(), Eigen::Vector3d::Zero());

    // Moving closes the window: 3 s at 200 Hz with 0.0035 rad/s of noise pin each axis to ~2.5e-4 rad/s.
    robot.drive(4.0, {0.5, 0.4});
    EXPECT_EQ(robot.estimator.windowsUsed(), 1u);
    for (int i = 0; i < 3; ++i)
    {
        EXPECT_NEAR(robot.estimator.bias()(i), bias(i), 1e-3) << "axis " << i;
        EXPECT_LT(robot.estimator.stddev(robot.sim.time())(i), 5e-4);
        EXPECT_GT(robot.estimator.stddev(robot.sim.time())(i), 1e-5);
    }
    const Eigen::Vector3d learned = robot.estimator.bias();

    // A stop shorter than the settling time teaches nothing.
    robot.drive(0.8, {0.0, 0.0});
    robot.drive(2.0, {0.5, -0.4});
    EXPECT_EQ(robot.estimator.windowsUsed(), 1u);
    EXPECT_EQ(robot.estimator.bias(), learned);

    // A second still window refines the estimate, and the corrected rates at rest average to zero.
    robot.drive(4.0, {0.0, 0.0});
    ASSERT_GT(robot.corrected, 500u);
    EXPECT_LT(std::abs(robot.correctedSum.z() / double(robot.corrected)), 1e-3);
    robot.drive(1.0, {0.3, 0.0});
    EXPECT_EQ(robot.estimator.windowsUsed(), 2u);
    EXPECT_EQ(robot.estimator.windowsDiscarded(), 0u);
    EXPECT_NEAR(robot.estimator.bias().z(), robot.sim.gyroBias().z(), 1e-3);
}

TEST(GyroBias, AWindowWithMotionInItIsDiscarded)
{
    ekf::GyroBiasEstimator estimator;
    estimator.setStill(true, 0.0, true);
    ImuSample s;
    for (int k = 0; k < 400; ++k)
    {
        s.t = 0.005 * k;
        s.w_imu = Eigen::Vector3d(0.0, 0.0, k == 200 ? 0.3 : 0.004); // pushed once
        EXPECT_NEAR(estimator.correct(s).w_imu.z(), s.w_imu.z(), 1e-12);
    }
    estimator.setStill(false, 2.0);
    EXPECT_EQ(estimator.windowsUsed(), 0u);
    EXPECT_EQ(estimator.windowsDiscarded(), 1u);
    EXPECT_EQ(estimator.bias(), Eigen::Vector3d::Zero());

    // The same window undisturbed is used; NaN samples are passed on but never learned from.
    estimator.setStill(true, 2.0, true);
    for (int k = 0; k < 400; ++k)
    {
        s.t = 2.0 + 0.005 * k;
        s.w_imu = Eigen::Vector3d(0.0, 0.0, k == 200 ? std::nan("") : (k % 2 ? 0.003 : 0.005));
        estimator.correct(s);
    }
    estimator.setStill(false, 4.0);
    EXPECT_EQ(estimator.windowsUsed(), 1u);
    EXPECT_NEAR(estimator.bias().z(), 0.004, 1e-5);
    s.w_imu = Eigen::Vector3d(0.0, 0.0, 0.1);
    EXPECT_NEAR(estimator.correct(s).w_imu.z(), 0.096, 1e-5);
}

TEST(GyroBias, RejectsNonsenseParameters)
{
    ekf::GyroBiasEstimator::Params p;
    p.motionRate = 0.0;
    EXPECT_THROW(ekf::GyroBiasEstimator{p}, std::invalid_argument);
    p = {};
    p.settleTime = std::nan("");
    EXPECT_THROW(ekf::GyroBiasEstimator{p}, std::invalid_argument);
    p = {};
    p.initialStddev = -1.0;
    EXPECT_THROW(ekf::GyroBiasEstimator{p}, std::invalid_argument);
}
