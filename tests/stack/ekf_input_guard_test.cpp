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

// The check samples pass before they reach the filter: finite values, stamps that neither go back nor run ahead.
#include "arcnav/ekf/InputGuard.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

using namespace arcnav;

TEST(InputGuard, RefusesNonFiniteAndJumpingSamplesAndSaysSoOncePerProblem)
{
    ekf::InputGuard guard("IMU", 0.5);
    std::vector<std::string> said;
    const auto report = [&](const std::string &s) { said.push_back(s); };
    ImuSample m;
    for (int k = 0; k < 10; ++k)
    {
        m.t = 0.005 * k;
        EXPECT_EQ(guard.check(m, m.t, report), ekf::InputProblem::None);
    }
    EXPECT_DOUBLE_EQ(guard.lastAccepted(), 0.045);

    ImuSample bad = m;
    bad.w_imu.z() = std::numeric_limits<double>::quiet_NaN();
    for (int k = 0; k < 3; ++k)
        EXPECT_EQ(guard.check(bad, m.t, report), ekf::InputProblem::NonFinite);
    bad = m;
    bad.varLinearAcceleration.x() = std::numeric_limits<double>::infinity();
    EXPECT_EQ(guard.check(bad, m.t, report), ekf::InputProblem::NonFinite);
    bad = m;
    bad.t = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(guard.check(bad, m.t, report), ekf::InputProblem::NonFinite);
    // A "no orientation" IMU (variance -1) is not bad.
    ImuSample noOrientation = m;
    noOrientation.t = 0.05;
    noOrientation.varOrientation = Eigen::Vector3d::Constant(-1.0);
    EXPECT_EQ(guard.check(noOrientation, 0.05, report), ekf::InputProblem::None);

    bad = m;
    bad.t = 0.01; // behind 0.05
    EXPECT_EQ(guard.check(bad, 0.06, report), ekf::InputProblem::StampBack);
    EXPECT_EQ(guard.check(bad, 0.06, report), ekf::InputProblem::StampBack);
    bad.t = 5.06; // the clock says 0.06
    EXPECT_EQ(guard.check(bad, 0.06, report), ekf::InputProblem::StampAhead);
    bad.t = 0.5; // 0.44 s ahead: within 0.5 s
    EXPECT_EQ(guard.check(bad, 0.06, report), ekf::InputProblem::None);

    EXPECT_EQ(guard.counts().nonFinite, 5u);
    EXPECT_EQ(guard.counts().stampBack, 2u);
    EXPECT_EQ(guard.counts().stampAhead, 1u);
    EXPECT_EQ(guard.counts().total(), 8u);
    ASSERT_EQ(said.size(), 3u); // once per problem
    EXPECT_NE(said[0].find("IMU: rejected a sample with a non-finite"), std::string::npos) << said[0];
    EXPECT_NE(said[1].find("before its last one"), std::string::npos) << said[1];
    EXPECT_NE(said[2].find("ahead of the clock"), std::string::npos) << said[2];
    EXPECT_DOUBLE_EQ(guard.lastAccepted(), 0.5);
}

TEST(InputGuard, ChecksEveryOdometryField)
{
    ekf::InputGuard guard("odometry");
    OdometryTwist m;
    EXPECT_TRUE(ekf::allFinite(m));
    for (int i = 0; i < 12; ++i)
    {
        OdometryTwist bad = m;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        if (i < 3)
            bad.v_base(i) = nan;
        else if (i < 6)
            bad.w_base(i - 3) = nan;
        else
            bad.variance(i - 6) = nan;
        EXPECT_FALSE(ekf::allFinite(bad)) << i;
        EXPECT_EQ(guard.check(bad, 0.0), ekf::InputProblem::NonFinite) << i;
    }
    EXPECT_EQ(guard.check(m, 0.0), ekf::InputProblem::None);
    EXPECT_THROW(ekf::InputGuard("x", -1.0), std::invalid_argument);
    EXPECT_THROW(ekf::InputGuard("x", std::nan("")), std::invalid_argument);
}
