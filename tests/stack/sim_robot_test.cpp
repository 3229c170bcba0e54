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

#include "StackTestSupport.h"

#include "arcnav/sim/DepthPng.h"
#include "arcnav/sim/DiffDriveSimulator.h"
#include "arcnav/sim/DriveScript.h"
#include "arcnav/common/Tum.h"

#include <gtest/gtest.h>

#include <fstream>
#include <numeric>

using namespace arcnav;
using namespace arcnav::sim;
using arcnav::DepthImage;

namespace
{
    OdometryParams quietOdometry()
    {
        OdometryParams o;
        o.wheelSpeedNoise = 0.0;
        return o;
    }
} // namespace

TEST(DiffDriveSimulator, DrivesStraightAndInACircle)
{
    DiffDriveSimulator sim(DiffDriveParams(), quietOdometry(), ImuParams(), Pose2{1.0, 2.0, 0.0});
    sim.advance(5.0, {0.5, 0.0});
    // Accelerating at 1 m/s^2 to 0.5 m/s costs 0.125 m against constant speed.
    EXPECT_NEAR(sim.pose().x, 1.0 + 2.5 - 0.125, 2e-3);
    EXPECT_NEAR(sim.pose().y, 2.0, 1e-9);
    EXPECT_NEAR(sim.time(), 5.0, 1e-12);

    // A full circle of radius v / w returns to the start.
    DiffDriveSimulator circle(DiffDriveParams(), quietOdometry(), ImuParams(), Pose2{});
    circle.advance(2.0, {0.0, 0.0});
    const double v = 0.4, w = 0.8;
    circle.advance(0.5, {v, w}); // ramp up
    const Pose2 start = circle.pose();
    circle.advance(2.0 * M_PI / w, {v, w});
    EXPECT_NEAR(circle.pose().x, start.x, 2e-3);
    EXPECT_NEAR(circle.pose().y, start.y, 2e-3);
}

TEST(DiffDriveSimulator, SpeedsAreClampedToTheLimits)
{
    DiffDriveParams robot;
    robot.maxLinearSpeed = 0.3;
    DiffDriveSimulator sim(robot, quietOdometry(), ImuParams(), Pose2{});
    sim.advance(2.0, {5.0, 0.0});
    EXPECT_NEAR(sim.velocity().v, 0.3, 1e-9);
}

TEST(DiffDriveSimulator, SensorsComeAtTheirRatesWithTheConfiguredErrors)
{
    DiffDriveParams robot;
    robot.rightWheelRadiusError = 0.01; // right wheel 1 % larger: the robot curves left while odometry says straight
    ImuParams imu;
    DiffDriveSimulator sim(robot, quietOdometry(), imu, Pose2{}, 3);
    sim.advance(10.0, {0.5, 0.0});
    const auto odometry = sim.takeOdometry();
    const auto samples = sim.takeImu();
    EXPECT_EQ(odometry.size(), 500u); // 50 Hz
    EXPECT_EQ(samples.size(), 2000u); // 200 Hz
    EXPECT_NEAR(odometry[1].t - odometry[0].t, 0.02, 1e-9);
    EXPECT_NEAR(samples[1].t - samples[0].t, 0.005, 1e-9);
    EXPECT_TRUE(sim.takeOdometry().empty()); // taken
    EXPECT_EQ(sim.groundTruth().size(), 2001u);

    // Odometry reports the nominal motion: straight at 0.5 m/s (to encoder resolution).
    const auto &last = odometry.back();
    EXPECT_NEAR(last.v_base.x(), 0.5, 0.01);
    EXPECT_NEAR(last.w_base.z(), 0.0, 0.02);
    EXPECT_GT(sim.pose().y, 0.05); // the truth curved left
    EXPECT_GT(sim.velocity().w, 0.0);
    EXPECT_DOUBLE_EQ(last.variance(0), 0.02 * 0.02);

    // The IMU: gyro reads the true yaw rate plus a small bias and noise; the accelerometer reads gravity.
    double gyroMean = 0.0, accelZ = 0.0;
    for (std::size_t i = 1000; i < samples.size(); ++i)
    {
        gyroMean += samples[i].w_imu.z();
        accelZ += samples[i].a_imu.z();
    }
    gyroMean /= 1000.0;
    accelZ /= 1000.0;
    EXPECT_NEAR(gyroMean, sim.velocity().w + sim.gyroBias().z(), 0.001);
    EXPECT_NEAR(accelZ, imu.gravity, 0.2);
    EXPECT_LT(std::abs(sim.gyroBias().z()), 0.01);
    EXPECT_NEAR(samples[50].a_imu.x(), 1.0, 0.2);   // accelerating at 1 m/s^2 during the first 0.5 s
    EXPECT_NEAR(samples[1500].a_imu.x(), 0.0, 0.2); // then cruising
}

TEST(DiffDriveSimulator, SameSeedSameRunAndGroundTruthWritesAsTum)
{
    DiffDriveSimulator a(DiffDriveParams(), OdometryParams(), ImuParams(), Pose2{}, 42);
    DiffDriveSimulator b(DiffDriveParams(), OdometryParams(), ImuParams(), Pose2{}, 42);
    a.advance(1.0, {0.3, 0.2});
    b.advance(1.0, {0.3, 0.2});
    EXPECT_EQ(a.takeImu().back().w_imu, b.takeImu().back().w_imu);

    const std::string path = stacktest::tmpPath("truth.tum");
    writeTum(path, a.groundTruth());
    std::ifstream in(path);
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(header, "# t x y z qx qy qz qw");
    int lines = 0;
    while (std::getline(in, line))
        ++lines;
    EXPECT_EQ(lines, 201);
    EXPECT_THROW(writeTum("/nonexistent/dir/truth.tum", a.groundTruth()), std::runtime_error);
}

TEST(DriveScript, RoundedRectangleClosesTheLoop)
{
    DiffDriveSimulator sim(DiffDriveParams(), quietOdometry(), ImuParams(), Pose2{2.0, 1.2, 0.0});
    const auto script = roundedRectangle(4.6, 0.5, 0.4, 0.5, 1);
    EXPECT_EQ(script.size(), 9u); // 4 straights, 4 corners, settle
    run(sim, script);
    // Acceleration limits cost a few centimetres at the start and stop.
    EXPECT_NEAR(sim.pose().x, 2.0, 0.15);
    EXPECT_NEAR(sim.pose().y, 1.2, 0.05);
    EXPECT_NEAR(std::abs(sim.pose().yaw), 0.0, 0.05);
    double maxY = 0.0;
    for (const auto &p : sim.groundTruth())
        maxY = std::max(maxY, p.p_world_base.y());
    EXPECT_NEAR(maxY, 1.2 + 0.5 + 2 * 0.4, 0.05);
}

TEST(DepthPng, WritesPngFilesAndNamesUnwritablePaths)
{
    DepthImage image;
    image.width = 4;
    image.height = 2;
    image.metres = {0.5f, 1.0f, 2.0f, NAN, 0.0f, 3.0f, 6.0f, 7.0f};
    for (const auto format : {DepthPngFormat::Preview8, DepthPngFormat::Millimetres16})
    {
        const std::string path = stacktest::tmpPath(format == DepthPngFormat::Preview8 ? "d8.png" : "d16.png");
        writeDepthPng(path, image, format);
        std::ifstream in(path, std::ios::binary);
        char signature[8] = {};
        in.read(signature, 8);
        EXPECT_EQ(std::string(signature + 1, 3), "PNG");
    }
    try
    {
        writeDepthPng("/nonexistent/dir/d.png", image);
        FAIL() << "no error";
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/d.png"), std::string::npos);
    }
}
