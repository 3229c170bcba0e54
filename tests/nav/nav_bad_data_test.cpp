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

// The demo on bad sensor data (DemoOptions::faults): the samples and frames are refused and said so once, the
// robot stands while a sensor is silent, the map stays right, and the goal is still reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "arcnav/common/Error.h"
#include "arcnav/common/Tum.h"
#include "arcnav/mapping/MapIO.h"
#include "arcnav/nav/Navigator.h"

namespace
{
    using arcnav::nav::SensorFault;
    using Kind = SensorFault::Kind;

    /** The short lab run (following from about 21.7 s to 30 s) with \e faults, writing into a folder of its own. */
    arcnav::nav::DemoSummary labWith(const std::vector<SensorFault> &faults, const std::string &name)
    {
        arcnav::nav::DemoOptions o;
        o.shortMode = true;
        o.outDir = std::string(ARCNAV_NAV_TEST_TMP) + "/" + name;
        std::filesystem::remove_all(o.outDir);
        o.faults = faults;
        return arcnav::nav::runDemo(o);
    }

    /** How many logged decisions contain \e text. */
    std::size_t said(const arcnav::nav::DemoSummary &s, const std::string &text)
    {
        return std::size_t(std::count_if(s.decisions.begin(), s.decisions.end(),
                                         [&](const std::string &d) { return d.find(text) != std::string::npos; }));
    }

    /** How far the true robot moved between \e t0 and \e t1 [m]. */
    double movedBetween(const std::string &outDir, double t0, double t1)
    {
        const auto truth = arcnav::readTum(outDir + "/ground_truth.tum");
        Eigen::Vector3d a = Eigen::Vector3d::Constant(NAN), b = a;
        for (const auto &p : truth)
        {
            if (p.t <= t0)
                a = p.p_world_base;
            if (p.t <= t1)
                b = p.p_world_base;
        }
        return (b - a).norm();
    }

    /** Free voxels of the map at \e path outside the lab's room, below its walls' top. */
    std::size_t freeBehindTheWalls(const std::string &path)
    {
        const auto map = arcnav::loadMap(path);
        std::size_t n = 0;
        for (auto it = map->begin_leafs(); it != map->end_leafs(); ++it)
        {
            const double x = it.getX(), y = it.getY(), z = it.getZ(), h = 0.5 * it.getSize();
            const bool outside = x + h < -0.1 || x - h > 10.1 || y + h < -0.1 || y - h > 8.1;
            if (outside && z - h < 2.4 && !map->isNodeOccupied(*it))
                ++n;
        }
        return n;
    }

    std::string dir(const std::string &name)
    {
        return std::string(ARCNAV_NAV_TEST_TMP) + "/" + name;
    }
} // namespace

TEST(NavBadData, NonFiniteSamplesAndJumpingStampsAreRejectedOnceAndTheRobotStandsMeanwhile)
{
    const arcnav::nav::DemoSummary s = labWith({{Kind::ImuNonFinite, 23.0, 1.0},
                                                {Kind::OdometryNonFinite, 25.0, 0.5},
                                                {Kind::StampBack, 26.5, 0.5},
                                                {Kind::StampAhead, 28.0, 0.5}},
                                               "bad_samples");
    EXPECT_TRUE(s.goalReached) << s.ending;
    EXPECT_EQ(s.collisions, 0);
    // 200 Hz IMU for 1 s non-finite and 2 x 0.5 s of jumped stamps; 50 Hz odometry for 0.5 s + 2 x 0.5 s.
    EXPECT_GE(s.imuRejected, 380u);
    EXPECT_LE(s.imuRejected, 420u);
    EXPECT_GE(s.odometryRejected, 70u);
    EXPECT_LE(s.odometryRejected, 80u);
    // Each problem of each sensor is said once.
    EXPECT_EQ(said(s, "IMU: rejected a sample with a non-finite"), 1u);
    EXPECT_EQ(said(s, "odometry: rejected a sample with a non-finite"), 1u);
    EXPECT_EQ(said(s, "IMU: rejected a sample stamped"), 2u); // once back, once ahead
    EXPECT_EQ(said(s, "odometry: rejected a sample stamped"), 2u);
    EXPECT_EQ(said(s, "before its last one"), 2u);
    EXPECT_EQ(said(s, "ahead of the clock"), 2u);
    // Without a usable sample the robot does not drive on dead reckoning of nothing: it stands.
    EXPECT_GE(s.sensorStops, 4);
    // The watchdog names the first silent sensor: the IMU once; odometry for its NaN and for both jumps.
    EXPECT_EQ(said(s, "IMU silent: stop until it is back"), 1u);
    EXPECT_EQ(said(s, "odometry silent: stop until it is back"), 3u);
    EXPECT_EQ(said(s, "back: drive on"), 4u);
    EXPECT_LT(movedBetween(dir("bad_samples"), 23.8, 24.0), 0.01);
    // The estimate did not swallow the bad samples.
    EXPECT_LT(s.ekfRmse, 0.2);
}

TEST(NavBadData, DepthFramesWithoutDataOrSaturatedAreRejectedAndTheMapIsNotCleared)
{
    const arcnav::nav::DemoSummary clean = labWith({}, "depth_clean");
    const arcnav::nav::DemoSummary s =
        labWith({{Kind::DepthNaN, 22.0, 2.0}, {Kind::DepthZero, 24.0, 1.5}, {Kind::DepthMax, 26.0, 1.5}}, "depth_bad");
    EXPECT_TRUE(clean.goalReached) << clean.ending;
    EXPECT_TRUE(s.goalReached) << s.ending;
    EXPECT_EQ(s.collisions, 0);
    EXPECT_EQ(clean.framesRejected, 0u);
    EXPECT_EQ(clean.pixelsWithoutData, 0u);
    // 3 s of live frames at 10 Hz and the map frames among them; half of every pixel NaN for 2 s.
    EXPECT_GE(s.framesRejected, 28u);
    EXPECT_GT(s.pixelsWithoutData, 0u);
    EXPECT_EQ(said(s, "live camera: rejected a depth frame without data"), 1u);
    EXPECT_EQ(said(s, "live camera: rejected a depth frame beyond the sensor's range"), 1u);
    EXPECT_EQ(said(s, "pixels without data: those pixels are skipped"), 1u + said(s, "map camera: a depth frame with"));
    // No usable live frame for 1.5 s twice: the robot stands rather than drives blind.
    EXPECT_GE(s.sensorStops, 2);
    EXPECT_LT(movedBetween(dir("depth_bad"), 25.2, 25.5), 0.01);

    // The map: a saturated frame, inserted, clears free space along every pixel's ray out to the camera's range,
    // through the lab's walls (its room spans x 0-10 m, y 0-8 m, 2.5 m high). Neither run may know free space
    // behind a wall.
    EXPECT_EQ(freeBehindTheWalls(dir("depth_clean") + "/map.bt"), 0u);
    EXPECT_EQ(freeBehindTheWalls(dir("depth_bad") + "/map.bt"), 0u);
}

TEST(NavBadData, SilentSensorsStopTheRobotUntilTheyAreBack)
{
    // Each sensor silent for several seconds, one after the other.
    const arcnav::nav::DemoSummary s =
        labWith({{Kind::ImuMissing, 23.0, 3.0}, {Kind::OdometryMissing, 27.0, 3.0}, {Kind::CameraMissing, 31.0, 3.0}},
                "silent");
    EXPECT_TRUE(s.goalReached) << s.ending;
    EXPECT_EQ(s.collisions, 0);
    EXPECT_EQ(s.sensorStops, 3);
    EXPECT_EQ(said(s, "IMU silent: stop until it is back"), 1u);
    EXPECT_EQ(said(s, "odometry silent: stop until it is back"), 1u);
    EXPECT_EQ(said(s, "live camera silent: stop until it is back"), 1u);
    EXPECT_EQ(said(s, "back: drive on"), 3u);
    // Each stop lasts the silence less the time to notice it: 3 - 0.25, 3 - 0.25, 3 - 0.5 s.
    EXPECT_GT(s.blindSeconds, 7.5);
    EXPECT_LT(s.blindSeconds, 8.5);
    EXPECT_LT(movedBetween(dir("silent"), 24.0, 26.0), 0.01);
    EXPECT_LT(movedBetween(dir("silent"), 28.0, 30.0), 0.01);
    EXPECT_LT(movedBetween(dir("silent"), 32.0, 34.0), 0.01);
    EXPECT_EQ(s.imuRejected + s.odometryRejected + s.framesRejected, 0u); // missing is not bad
    EXPECT_LT(s.ekfRmse, 0.2);
}

TEST(NavBadData, FaultOptionsAreParsedAndBadOnesNamed)
{
    const SensorFault f = arcnav::nav::parseSensorFault("depth-max@18.5+2");
    EXPECT_EQ(f.kind, Kind::DepthMax);
    EXPECT_DOUBLE_EQ(f.start, 18.5);
    EXPECT_DOUBLE_EQ(f.duration, 2.0);
    EXPECT_TRUE(f.active(18.5));
    EXPECT_FALSE(f.active(20.5));
    for (const Kind k :
         {Kind::ImuNonFinite, Kind::OdometryNonFinite, Kind::StampBack, Kind::StampAhead, Kind::ImuMissing,
          Kind::OdometryMissing, Kind::CameraMissing, Kind::DepthNaN, Kind::DepthZero, Kind::DepthMax})
        EXPECT_EQ(arcnav::nav::parseSensorFault(std::string(arcnav::nav::toString(k)) + "@1+1").kind, k);
    for (const char *bad : {"imu-nan", "imu-nan@1", "imu-nan@-1+1", "imu-nan@1+0", "imu-nan@x+1", "imu-nan@1+nan",
                            "gps-lost@1+1", "@1+1"})
    {
        try
        {
            arcnav::nav::parseSensorFault(bad, "--fault");
            ADD_FAILURE() << bad << " accepted";
        }
        catch (const arcnav::Error &e)
        {
            EXPECT_EQ(e.input(), "--fault") << bad;
        }
    }
}
