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

#include "arcnav/ekf/Config.h"
#include "arcnav/common/Error.h"

#include <gtest/gtest.h>

using namespace arcnav;
using namespace arcnav::ekf;

namespace
{
    /** Parses \a yaml and returns the arcnav::Error's message (fails the test when nothing is thrown). */
    std::string configErrorOf(const std::string &yaml, std::string *field = nullptr)
    {
        try
        {
            parseConfig(yaml, "robot.yaml");
        }
        catch (const arcnav::Error &e)
        {
            if (field)
                *field = e.field();
            return e.what();
        }
        ADD_FAILURE() << "no arcnav::Error for:\n" << yaml;
        return "";
    }

    const char *const MASK_TWIST = "[false, false, false, false, false, false, true, false, false, false, false, "
                                   "true, false, false, false]";
} // namespace

TEST(EkfConfig, ReadsRobotLocalizationKeys)
{
    const EkfConfig c = parseConfig(stacktest::planarConfigYaml(), "robot.yaml");
    EXPECT_DOUBLE_EQ(c.frequency, 50.0);
    EXPECT_TRUE(c.filter.twoDMode);
    EXPECT_TRUE(c.filter.smoothLaggedData);
    EXPECT_DOUBLE_EQ(c.filter.historyLength, 2.0);
    ASSERT_EQ(c.sensors.size(), 2u);
    EXPECT_EQ(c.sensors[0].name, "odom0");
    EXPECT_EQ(c.sensors[0].type, SensorType::Odometry);
    EXPECT_TRUE(c.sensors[0].mask[VX]);
    EXPECT_TRUE(c.sensors[0].mask[VYAW]);
    EXPECT_FALSE(c.sensors[0].mask[X]);
    EXPECT_DOUBLE_EQ(c.sensors[0].twistRejectionThreshold, 5.0);
    EXPECT_EQ(c.sensors[0].poseRejectionThreshold, NO_REJECTION);
    EXPECT_EQ(c.sensors[1].name, "imu0");
    EXPECT_TRUE(c.sensors[1].removeGravitationalAcceleration);
    EXPECT_DOUBLE_EQ(c.filter.initialState(X), 2.0);
    // Defaults of robot_localization.
    EXPECT_DOUBLE_EQ(c.filter.processNoiseCovariance(X, X), 0.05);
    EXPECT_DOUBLE_EQ(c.filter.initialEstimateCovariance(YAW, YAW), 1e-9);
    EXPECT_DOUBLE_EQ(c.gravitationalAcceleration, 9.80665);
}

TEST(EkfConfig, AcceptsRos2ParameterLayoutAndFullCovariance)
{
    std::string matrix = "[";
    for (int i = 0; i < 225; ++i)
        matrix += (i ? ", " : "") + std::string(i % 16 == 0 ? "0.5" : "0");
    matrix += "]";
    const std::string yaml = std::string("ekf_filter_node:\n  ros__parameters:\n    frequency: 10.0\n"
                                         "    odom_frame: odom\n    process_noise_covariance: ") +
                             matrix + "\n    odom0: wheels.csv\n    odom0_config: " + MASK_TWIST + "\n";
    const EkfConfig c = parseConfig(yaml, "/data/robot.yaml");
    EXPECT_DOUBLE_EQ(c.frequency, 10.0);
    EXPECT_DOUBLE_EQ(c.filter.processNoiseCovariance(7, 7), 0.5);
    EXPECT_DOUBLE_EQ(c.filter.processNoiseCovariance(7, 6), 0.0);
    ASSERT_EQ(c.sensors.size(), 1u);
    EXPECT_EQ(c.sensors[0].path, "/data/wheels.csv"); // relative to the config file
    ASSERT_EQ(c.warnings.size(), 1u);
    EXPECT_NE(c.warnings[0].find("odom_frame"), std::string::npos);
}

TEST(EkfConfig, MaskOfWrongLengthNamesFieldAndExpectation)
{
    std::string field;
    const std::string message = configErrorOf("odom0_config: [true, false]\n", &field);
    EXPECT_EQ(field, "odom0_config");
    EXPECT_NE(message.find("robot.yaml"), std::string::npos);
    EXPECT_NE(message.find("15 booleans"), std::string::npos);
    EXPECT_NE(message.find("a list of 2"), std::string::npos);
}

TEST(EkfConfig, NonBooleanMaskEntryNamesTheStateVariable)
{
    std::string field;
    const std::string message = configErrorOf(
        "imu0_config: [false, false, false, false, false, maybe, false, false, false, false, false, true, "
        "false, false, false]\n",
        &field);
    EXPECT_EQ(field, "imu0_config[5] (yaw)");
    EXPECT_NE(message.find("true or false"), std::string::npos);
    EXPECT_NE(message.find("'maybe'"), std::string::npos);
}

TEST(EkfConfig, OdometryPoseFieldsAreRefusedBecauseTheCsvHasTwistOnly)
{
    std::string field;
    const std::string message = configErrorOf("odom0_config: [true, false, false, false, false, false, true, false, "
                                              "false, false, false, true, false, false, false]\n",
                                              &field);
    EXPECT_EQ(field, "odom0_config[0] (x)");
    EXPECT_NE(message.find("twist only"), std::string::npos);
}

TEST(EkfConfig, BadNumbersAndUnknownKeysAreNamed)
{
    std::string field;
    EXPECT_NE(configErrorOf("frequency: -3\n", &field).find("a number > 0"), std::string::npos);
    EXPECT_EQ(field, "frequency");
    EXPECT_NE(configErrorOf("frequency: fast\n", &field).find("'fast'"), std::string::npos);
    EXPECT_NE(configErrorOf("history_length: -1\n", &field).find(">= 0"), std::string::npos);
    EXPECT_EQ(field, "history_length");
    EXPECT_NE(configErrorOf("two_d_mode: 3\n", &field).find("true or false"), std::string::npos);
    EXPECT_NE(configErrorOf("frequncy: 30\n", &field).find("unknown key"), std::string::npos);
    EXPECT_EQ(field, "frequncy");
    EXPECT_NE(configErrorOf("process_noise_covariance: [1, 2, 3]\n", &field).find("225"), std::string::npos);
    EXPECT_NE(
        configErrorOf(std::string("odom0_config: ") + MASK_TWIST + "\nodom0_twist_rejection_threshold: 0\n", &field)
            .find("> 0"),
        std::string::npos);
    EXPECT_EQ(field, "odom0_twist_rejection_threshold");
    EXPECT_NE(configErrorOf("odom0: wheels.csv\n", &field).find("15 booleans"), std::string::npos);
    EXPECT_EQ(field, "odom0_config");
}

TEST(EkfConfig, SyntaxErrorAndMissingFileNameTheFile)
{
    EXPECT_NE(configErrorOf("frequency: [1, 2\n").find("valid YAML"), std::string::npos);
    try
    {
        loadConfig("/nonexistent/ekf.yaml");
        FAIL() << "no error for a missing file";
    }
    catch (const arcnav::Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/ekf.yaml"), std::string::npos);
    }
}
