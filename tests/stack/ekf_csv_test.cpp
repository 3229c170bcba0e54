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

#include "arcnav/common/Error.h"
#include "arcnav/ekf/OfflineFusion.h"
#include "arcnav/ekf/SensorCsv.h"
#include "arcnav/ekf/TrajectoryError.h"

#include <gtest/gtest.h>

using namespace arcnav;
using namespace arcnav::ekf;

namespace
{
    const char *const ODOM_HEADER = "t,vx,vy,vz,wx,wy,wz,var_vx,var_vy,var_vz,var_wx,var_wy,var_wz\n";

    /** The line of a CSV error: its input is "file:line". */
    int lineOf(const arcnav::Error &e)
    {
        return std::stoi(e.input().substr(e.input().rfind(':') + 1));
    }

    arcnav::Error odometryErrorOf(const std::string &name, const std::string &text)
    {
        const std::string path = stacktest::tmpPath(name);
        stacktest::writeFile(path, text);
        try
        {
            readOdometryCsv(path);
        }
        catch (const arcnav::Error &e)
        {
            return e;
        }
        ADD_FAILURE() << "no arcnav::Error for " << name;
        return arcnav::Error("", "", "");
    }
} // namespace

TEST(SensorCsv, OdometryAndImuRoundTrip)
{
    std::vector<OdometryTwist> odometry(3);
    for (int i = 0; i < 3; ++i)
    {
        odometry[i].t = 0.02 * i;
        odometry[i].v_base = Eigen::Vector3d(0.5 + i, 0, 0);
        odometry[i].w_base = Eigen::Vector3d(0, 0, 0.1 * i);
    }
    const std::string odomPath = stacktest::tmpPath("roundtrip_odom.csv");
    writeOdometryCsv(odomPath, odometry);
    const auto odometryBack = readOdometryCsv(odomPath);
    ASSERT_EQ(odometryBack.size(), 3u);
    EXPECT_DOUBLE_EQ(odometryBack[2].v_base.x(), 2.5);
    EXPECT_DOUBLE_EQ(odometryBack[2].w_base.z(), 0.2);
    EXPECT_DOUBLE_EQ(odometryBack[1].variance(3), 1e-3);

    std::vector<ImuSample> imu(2);
    imu[1].t = 0.005;
    imu[1].q_world_imu = quaternionFromRollPitchYaw(0.1, -0.2, 2.0);
    imu[1].a_imu = Eigen::Vector3d(0.1, 0.2, 9.8);
    imu[1].varOrientation(0) = -1.0; // no orientation
    const std::string imuPath = stacktest::tmpPath("roundtrip_imu.csv");
    writeImuCsv(imuPath, imu);
    const auto imuBack = readImuCsv(imuPath);
    ASSERT_EQ(imuBack.size(), 2u);
    EXPECT_TRUE(imuBack[0].hasOrientation());
    EXPECT_FALSE(imuBack[1].hasOrientation());
    EXPECT_DOUBLE_EQ(imuBack[1].a_imu.z(), 9.8);

    const Eigen::Vector3d rpy = rollPitchYaw(quaternionFromRollPitchYaw(0.1, -0.2, 2.0));
    EXPECT_NEAR(rpy(0), 0.1, 1e-12);
    EXPECT_NEAR(rpy(1), -0.2, 1e-12);
    EXPECT_NEAR(rpy(2), 2.0, 1e-12);
}

TEST(SensorCsv, TumRoundTrip)
{
    std::vector<StampedPose> poses(2);
    poses[1].t = 1.5;
    poses[1].p_world_base = Eigen::Vector3d(1, 2, 3);
    poses[1].q_world_base = quaternionFromRollPitchYaw(0, 0, 1.0);
    const std::string path = stacktest::tmpPath("roundtrip.tum");
    writeTum(path, poses);
    const auto back = readTum(path);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_DOUBLE_EQ(back[1].p_world_base.y(), 2.0);
    EXPECT_NEAR(back[1].q_world_base.angularDistance(poses[1].q_world_base), 0.0, 1e-9);
}

TEST(SensorCsv, WrongHeaderNamesFileAndLine)
{
    const arcnav::Error e = odometryErrorOf("bad_header.csv", "time,vx\n0,1\n");
    EXPECT_EQ(lineOf(e), 1);
    EXPECT_EQ(e.field(), "<header>");
    EXPECT_NE(std::string(e.what()).find("bad_header.csv:1"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("t,vx,vy"), std::string::npos);
}

TEST(SensorCsv, NonNumberNamesLineAndColumn)
{
    const arcnav::Error e =
        odometryErrorOf("bad_number.csv", std::string(ODOM_HEADER) + "0.00,0.5,0,0,0,0,0.1,1,1,1,1,1,1\n"
                                                                     "0.02,0.5,0,0,0,0,abc,1,1,1,1,1,1\n");
    EXPECT_EQ(lineOf(e), 3);
    EXPECT_EQ(e.field(), "wz");
    EXPECT_NE(std::string(e.what()).find("bad_number.csv:3: wz: expected a finite number, got 'abc'"),
              std::string::npos)
        << e.what();
}

TEST(SensorCsv, MissingFieldNegativeVarianceAndTimeGoingBackAreNamed)
{
    arcnav::Error e = odometryErrorOf("short_row.csv", std::string(ODOM_HEADER) + "0.00,0.5,0,0,0,0,0.1,1,1\n");
    EXPECT_EQ(e.field(), "var_vz"); // the 10th of 13 columns is the first missing one
    EXPECT_NE(std::string(e.what()).find("13 fields"), std::string::npos);

    e = odometryErrorOf("negative_variance.csv", std::string(ODOM_HEADER) + "0.00,0.5,0,0,0,0,0.1,1,1,1,1,-1,1\n");
    EXPECT_EQ(e.field(), "var_wy");
    EXPECT_NE(std::string(e.what()).find("variance >= 0"), std::string::npos);

    e = odometryErrorOf("time_back.csv", std::string(ODOM_HEADER) + "1.0,0.5,0,0,0,0,0.1,1,1,1,1,1,1\n"
                                                                    "0.5,0.5,0,0,0,0,0.1,1,1,1,1,1,1\n");
    EXPECT_EQ(lineOf(e), 3);
    EXPECT_EQ(e.field(), "t");

    e = odometryErrorOf("empty.csv", "");
    EXPECT_NE(std::string(e.what()).find("empty.csv"), std::string::npos);
}

TEST(SensorCsv, ImuQuaternionMustBeUnit)
{
    const std::string path = stacktest::tmpPath("bad_quaternion.csv");
    stacktest::writeFile(path, "t,qx,qy,qz,qw,wx,wy,wz,ax,ay,az,var_roll,var_pitch,var_yaw,var_wx,var_wy,var_wz,"
                               "var_ax,var_ay,var_az\n"
                               "0,0,0,0,2,0,0,0,0,0,9.8,0.01,0.01,0.01,0.01,0.01,0.01,0.1,0.1,0.1\n");
    try
    {
        readImuCsv(path);
        FAIL() << "no error";
    }
    catch (const arcnav::Error &e)
    {
        EXPECT_EQ(lineOf(e), 2);
        EXPECT_NE(std::string(e.what()).find("unit quaternion"), std::string::npos);
    }
}

TEST(SensorCsv, MissingFileAndMissingSensorPathAreNamed)
{
    EXPECT_THROW(readImuCsv("/nonexistent/imu.csv"), arcnav::Error);
    const EkfConfig config =
        parseConfig("odom0_config: [false, false, false, false, false, false, true, false, false, false, false, "
                    "true, false, false, false]\n",
                    "no_path.yaml");
    try
    {
        fuseFiles(config);
        FAIL() << "no error";
    }
    catch (const arcnav::Error &e)
    {
        EXPECT_EQ(e.field(), "odom0");
        EXPECT_NE(std::string(e.what()).find("no_path.yaml"), std::string::npos);
    }
}

TEST(SensorCsv, GravityIsRemovedWithTheImuOrientation)
{
    SensorConfig sensor;
    sensor.name = "imu0";
    sensor.type = SensorType::Imu;
    sensor.mask[AX] = sensor.mask[AY] = sensor.mask[AZ] = true;
    sensor.removeGravitationalAcceleration = true;
    ImuSample s;
    const double pitch = 0.3;
    s.q_world_imu = quaternionFromRollPitchYaw(0.0, pitch, 1.0);
    // At rest, pitched by 0.3 rad: the accelerometer reads +g (up) rotated into the body frame.
    s.a_imu = Eigen::Vector3d(-9.80665 * std::sin(pitch), 0.0, 9.80665 * std::cos(pitch));
    const auto ms = toMeasurements(s, sensor, false, 9.80665, Eigen::Vector3d::Zero());
    ASSERT_EQ(ms.size(), 1u);
    EXPECT_NEAR(ms[0].z(AX), 0.0, 1e-9);
    EXPECT_NEAR(ms[0].z(AZ), 0.0, 1e-9);
}

TEST(TrajectoryError, InterpolatesTheTruthAndSkipsWhatItCannotMatch)
{
    std::vector<StampedPose> truth(3), estimate(4);
    for (int i = 0; i < 3; ++i)
    {
        truth[i].t = 0.1 * i;
        truth[i].p_world_base = Eigen::Vector3d(i, 0, 0); // 10 m/s along x
        truth[i].q_world_base = quaternionFromRollPitchYaw(0, 0, 0.1 * i);
    }
    estimate[0].t = 0.05; // truth there: x = 0.5, yaw = 0.05
    estimate[0].p_world_base = Eigen::Vector3d(0.5, 0.3, 0.4);
    estimate[0].q_world_base = quaternionFromRollPitchYaw(0, 0, 0.15);
    estimate[1].t = 0.2; // exact
    estimate[1].p_world_base = Eigen::Vector3d(2, 0, 0);
    estimate[1].q_world_base = quaternionFromRollPitchYaw(0, 0, 0.2);
    estimate[2].t = 0.3; // after the truth ends
    estimate[3].t = -1.0;
    const TrajectoryError e = compareTrajectories(estimate, truth);
    ASSERT_EQ(e.errors.size(), 2u);
    EXPECT_NEAR(e.errors[0].position, 0.5, 1e-9);
    EXPECT_NEAR(e.errors[0].yaw, 0.1, 1e-9);
    EXPECT_NEAR(e.errors[1].position, 0.0, 1e-9);
    EXPECT_NEAR(e.positionRmse, std::sqrt(0.25 / 2), 1e-9);
    EXPECT_NEAR(e.positionMax, 0.5, 1e-9);
    EXPECT_EQ(compareTrajectories(estimate, truth, 0.05).errors.size(), 0u); // truth too sparse
}
