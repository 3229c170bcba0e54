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

// People around the robot: crossing from outside the camera's view, head-on, walking into the standing robot, a
// crowd, pacing across the goal. The robot never drives into a person, gives way where it can, and reaches its goal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "arcnav/common/Tum.h"
#include "arcnav/mapping/MapIO.h"
#include "arcnav/nav/Navigator.h"

namespace
{
    std::string tmp(const std::string &name)
    {
        return std::string(ARCNAV_NAV_TEST_TMP) + "/" + name;
    }

    /** The short demo in a 12 x 6 m room with \e people (and \e objects: YAML lines), from (2, 3) facing east to
        (9, 3): its mapping drive ends at about 21 s at (4.5, 3), then it follows the 4.5 m path. */
    arcnav::nav::DemoOptions peopleRun(const std::string &name, const std::string &people,
                                       const std::string &objects = "")
    {
        const std::string dir = tmp("people_" + name);
        std::filesystem::create_directories(dir);
        std::ofstream(dir + "/world.yaml") << "name: " << name << "\nobjects:\n"
                                           << "  - {type: room, min: [0, 0], max: [12, 6], height: 2.0}\n"
                                           << objects << "people:\n"
                                           << people;
        arcnav::nav::DemoOptions o;
        o.world = dir + "/world.yaml";
        o.shortMode = true;
        o.outDir = dir + "/out";
        o.hasStart = o.hasGoal = true;
        o.start = Eigen::Vector3d(2.0, 3.0, 0.0);
        o.goal = Eigen::Vector2d(9.0, 3.0);
        return o;
    }

    /** The collision monitor's stop margin: the closest a person may come while the robot moves [m]. */
    constexpr double stopMargin = 0.05;

    const char *sideWalker =
        "  - {name: side_walker, start: [6.5, 0.4], end: [6.5, 5.6], speed: 1.2, start_time: 23.0, ping_pong: false}\n";

    /** How far the true robot moved between \e t0 and \e t1 in the run written to \e outDir [m]. */
    double movedBetween(const std::string &outDir, double t0, double t1)
    {
        Eigen::Vector3d a = Eigen::Vector3d::Constant(NAN), b = a;
        for (const auto &p : arcnav::readTum(outDir + "/ground_truth.tum"))
        {
            if (p.t <= t0)
                a = p.p_world_base;
            if (p.t <= t1)
                b = p.p_world_base;
        }
        return (b - a).norm();
    }

    /** The time of a decision "...: 12.35 s: ..." (NaN when it has none). */
    double decisionTime(const std::string &d)
    {
        const std::size_t s = d.find(" s: ");
        if (s == std::string::npos)
            return NAN;
        const std::size_t b = d.rfind(' ', s - 1);
        return std::atof(d.substr(b == std::string::npos ? 0 : b + 1, s).c_str());
    }

    /** The run tracked the person, kept the stop margin from them while it moved, and reached its goal without a
        collision. */
    void expectTrackedPassedAndReached(const arcnav::nav::DemoSummary &s)
    {
        EXPECT_GE(s.minPersonClearanceMoving, stopMargin);
        EXPECT_GE(s.movingTracks, 1);
        EXPECT_TRUE(s.goalReached) << s.ending;
        EXPECT_EQ(s.collisions, 0);
    }
} // namespace

TEST(NavPeople, ContactWhileMovingIsCountedWhenNothingChecksTheCommands)
{
    // Without the collision monitor the robot drives at full speed into a person who crosses from its side.
    arcnav::nav::DemoOptions o = peopleRun("side_unchecked", sideWalker);
    o.collisionMonitor = o.tracking = false;
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(o);
    EXPECT_GE(s.personContactsMoving, 1);
    EXPECT_EQ(s.personContacts, s.personContactsMoving + s.personContactsStanding);
    EXPECT_LT(s.minPersonClearanceMoving, 0.0);
    bool logged = false;
    for (const std::string &d : s.decisions)
        logged = logged || d.find("contact with side_walker (robot at ") != std::string::npos;
    EXPECT_TRUE(logged) << ::testing::PrintToString(s.decisions);
}

TEST(NavPeople, PersonCrossingFromOutsideTheCameraViewIsNotDrivenInto)
{
    // The walker comes from the robot's right at 1.2 m/s, outside the camera's 87 degree view until about a second
    // before it would meet the robot: the safety lidar tracks it, the monitor stops or steers the robot.
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(peopleRun("side", sideWalker));
    EXPECT_EQ(s.personContacts, 0) << ::testing::PrintToString(s.decisions);
    expectTrackedPassedAndReached(s);
}

TEST(NavPeople, PersonWalkingHeadOnIsGivenWay)
{
    // The walker comes down the robot's path towards it at 1 m/s and walks on through where the robot was.
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(peopleRun(
        "head_on",
        "  - {name: oncoming, start: [11.0, 3.0], end: [1.0, 3.0], speed: 1.0, start_time: 22.0, ping_pong: false}\n"));
    EXPECT_EQ(s.personContacts, 0) << ::testing::PrintToString(s.decisions);
    EXPECT_GE(s.monitorGiveWays, 1);
    EXPECT_GE(s.minPersonClearanceMoving, stopMargin);
    EXPECT_TRUE(s.goalReached) << s.ending;
    EXPECT_EQ(s.collisions, 0);
}

TEST(NavPeople, PersonWalkingIntoTheStandingRobotIsGivenWay)
{
    // While the robot stands still at power-on, the walker comes from its right, straight at it.
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(peopleRun(
        "walked_into",
        "  - {name: walker, start: [2.0, 0.4], end: [2.0, 5.6], speed: 0.8, start_time: 0.5, ping_pong: false}\n"));
    EXPECT_EQ(s.personContacts, 0) << ::testing::PrintToString(s.decisions);
    EXPECT_GE(s.monitorGiveWays, 1);
    EXPECT_TRUE(s.goalReached) << s.ending;
    EXPECT_EQ(s.collisions, 0);
}

TEST(NavPeople, BlindRobotStandsAndGivesNoWay)
{
    // The walker of the test above, while the robot's odometry is silent from 0.5 s to 4.5 s: its pose rests on the
    // gyro alone, and a step aside would be a motion blind. From when the silence is noticed (0.25 s) to when the
    // odometry is back the robot stands, walked into or not, and the safety stage says why.
    arcnav::nav::DemoOptions o = peopleRun(
        "walked_into_blind",
        "  - {name: walker, start: [2.0, 0.4], end: [2.0, 5.6], speed: 0.8, start_time: 0.5, ping_pong: false}\n");
    o.faults = {{arcnav::nav::SensorFault::Kind::OdometryMissing, 0.5, 4.0}};
    o.maxDriveTime = 20.0;
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(o);
    EXPECT_LT(movedBetween(o.outDir, 0.8, 4.5), 0.005);
    // decisions.log: the run's decisions and the monitor's own log.
    std::ifstream log(o.outDir + "/decisions.log");
    int blind = 0;
    for (std::string line; std::getline(log, line);)
    {
        if (line.find("give way") != std::string::npos)
        {
            EXPECT_FALSE(decisionTime(line) < 4.5) << line;
        }
        if (line.find("stop (blind: odometry silent") != std::string::npos && decisionTime(line) > 0.5 &&
            decisionTime(line) < 1.0)
            ++blind;
    }
    EXPECT_GE(blind, 1);
    EXPECT_EQ(s.personContactsMoving, 0) << ::testing::PrintToString(s.decisions);
}

TEST(NavPeople, CrowdOfThreeIsNeverDrivenInto)
{
    // Three walkers cross and stop on the robot's way, one coming along it. They do not look where they go: one that
    // stops, turns and walks into the robot as it backs away is not what its track predicted, and may touch it
    // while it stands (at most one of them).
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(peopleRun(
        "crowd", "  - {name: a, route: [[6.0, 0.5], [6.3, 3.0], [6.0, 5.5]], pauses: [0, 1.5, 0], speed: 1.0, "
                 "start_time: 22.0}\n"
                 "  - {name: b, route: [[10.5, 2.5], [4.0, 3.4]], speed: 0.9, start_time: 20.0, ping_pong: false}\n"
                 "  - {name: c, route: [[7.5, 5.5], [7.8, 1.0], [9.5, 1.5]], pauses: [0, 0, 2], speed: 1.2, "
                 "start_time: 24.0}\n"));
    EXPECT_EQ(s.personContactsMoving, 0) << ::testing::PrintToString(s.decisions);
    EXPECT_LE(s.personContactsStanding, 1) << ::testing::PrintToString(s.decisions);
    EXPECT_GE(s.movingTracks, 3);
    EXPECT_TRUE(s.goalReached) << s.ending;
    EXPECT_EQ(s.collisions, 0);
}

TEST(NavPeople, PersonPacingAcrossTheGoalLeavesNoTrailAndTheGoalIsReachedOnceItStepsAside)
{
    // The walker paces across the goal from the robot's mapping drive on, standing on the goal 2.5 s each time,
    // then steps aside for good at about 39 s. Its trail does not stay in the map: the goal is reached.
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(peopleRun(
        "pacing", "  - {name: pacer, route: [[9.0, 1.0], [9.0, 3.0], [9.0, 5.0], [9.0, 3.0], [9.0, 1.0], [9.0, 3.0], "
                  "[9.0, 5.0], [9.0, 3.0], [9.0, 1.0], [11.0, 0.8]], pauses: [0, 2.5, 0, 2.5, 0, 2.5, 0, 2.5, 0, 0], "
                  "speed: 0.8, start_time: 10.0, ping_pong: false}\n"));
    EXPECT_TRUE(s.goalReached) << s.ending << ::testing::PrintToString(s.decisions);
    EXPECT_EQ(s.personContactsMoving, 0) << ::testing::PrintToString(s.decisions);
    EXPECT_GE(s.pixelsMasked, 1000u);
    // No occupied voxel where the walker paced, in the planning body's band (z 0.06-1.17 m).
    const auto tree = arcnav::loadMap(tmp("people_pacing/out/map.bt"));
    std::size_t trail = 0;
    for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it)
        trail += tree->isNodeOccupied(*it) && std::abs(it.getX() - 9.0) < 0.3 && it.getY() > 1.3 && it.getY() < 4.7 &&
                 it.getZ() > 0.06 && it.getZ() < 1.17;
    EXPECT_EQ(trail, 0u);
}

namespace
{
    /** Occupied voxels of the map in \e file within \e reach of \e at, 0.1-1.6 m up. */
    std::size_t occupiedNear(const std::string &file, const Eigen::Vector2d &at, double reach)
    {
        const auto tree = arcnav::loadMap(file);
        std::size_t n = 0;
        for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it)
            n += tree->isNodeOccupied(*it) && std::hypot(it.getX() - at.x(), it.getY() - at.y()) < reach &&
                 it.getZ() > 0.1 && it.getZ() < 1.6;
        return n;
    }
} // namespace

TEST(NavPeople, PersonWhoStoodSincePowerOnLeavesNoObstacleWhereTheyStoodOnceTheyWalkOff)
{
    // The walker stands beside the robot's way from power-on, so the mapping drive maps it as an obstacle; once the
    // robot has driven past, it walks off behind it, where the camera no longer looks. The safety lidar's beams
    // through its old spot free it from the map.
    const Eigen::Vector2d spot(3.5, 4.3);
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(peopleRun(
        "stood",
        "  - {name: stander, route: [[3.5, 4.3], [1.0, 4.3]], speed: 1.0, start_time: 24.0, ping_pong: false}\n"));
    EXPECT_TRUE(s.goalReached) << s.ending << ::testing::PrintToString(s.decisions);
    EXPECT_EQ(s.personContacts, 0) << ::testing::PrintToString(s.decisions);
    EXPECT_GE(s.movingTracks, 1);
    EXPECT_GT(occupiedNear(tmp("people_stood/out/map_after_mapping.bt"), spot, 0.3), 10u);
    EXPECT_GT(s.voxelsCleared, 0u);
    EXPECT_EQ(occupiedNear(tmp("people_stood/out/map.bt"), spot, 0.3), 0u);
}

TEST(NavPeople, PersonWhoStoodSincePowerOnAndSetsOffBesideThePassingRobotIsNotDrivenInto)
{
    // The walker stands 0.85 m beside the robot's way from power-on (the mapping drive maps it) and sets off across
    // the way as the robot comes past. A person-sized column on the map standing free is tracked as a possible person
    // and passed slowly: the tracker follows it from its first step.
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(peopleRun(
        "stood_sets_off",
        "  - {name: stander, route: [[7.0, 3.85], [7.0, 0.8]], speed: 1.0, start_time: 25.5, ping_pong: false}\n"));
    EXPECT_EQ(s.personContactsMoving, 0) << ::testing::PrintToString(s.decisions);
    expectTrackedPassedAndReached(s);
}

TEST(NavPeople, PersonStandingOnTheGoalSincePowerOnIsWaitedFor)
{
    // The goal is in a corridor 1.2 m wide, and a walker stands on it from power-on until 45 s: the map holds the
    // walker, so the goal is not free and no free pose nearer to it is left once the robot is at the corridor's mouth.
    // The walker is a possible person at the goal: the robot waits for it to leave instead of giving up.
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(
        peopleRun("on_goal",
                  "  - {name: stander, route: [[9.0, 3.0], [11.5, 3.0]], speed: 1.0, start_time: 45.0, "
                  "ping_pong: false}\n",
                  "  - {type: box, name: wall_s, center: [10.0, 2.35, 1.0], size: [4.0, 0.1, 2.0]}\n"
                  "  - {type: box, name: wall_n, center: [10.0, 3.65, 1.0], size: [4.0, 0.1, 2.0]}\n"));
    EXPECT_TRUE(s.goalReached) << s.ending << ::testing::PrintToString(s.decisions);
    bool waited = false;
    for (const std::string &d : s.decisions)
        waited = waited || d.find("is at the goal: wait for it to leave") != std::string::npos;
    EXPECT_TRUE(waited) << ::testing::PrintToString(s.decisions);
    EXPECT_EQ(s.personContactsMoving, 0) << ::testing::PrintToString(s.decisions);
    EXPECT_EQ(s.collisions, 0);
}

TEST(NavPeople, PersonWhoLeavesTheGoalPastTheRobotLeavesNoObstacleWhereTheyStood)
{
    // As above, but the walker leaves the goal at 45 s back along the corridor, through the robot waiting at its
    // mouth, and out. The map holds the walker's whole body where it stood; the camera's view from the mouth, 0.8 m
    // away, does not reach up the edge of its spot, and the scan plane passes there through voxels the camera has
    // already freed below. Once the scan sees through the middle of the spot, the spot is freed whole.
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(
        peopleRun("leaves_goal",
                  "  - {name: stander, route: [[9.0, 3.0], [7.6, 3.0], [7.6, 0.6]], speed: 0.8, start_time: 45.0, "
                  "ping_pong: false}\n",
                  "  - {type: box, name: wall_s, center: [10.0, 2.35, 1.0], size: [4.0, 0.1, 2.0]}\n"
                  "  - {type: box, name: wall_n, center: [10.0, 3.65, 1.0], size: [4.0, 0.1, 2.0]}\n"));
    EXPECT_TRUE(s.goalReached) << s.ending << ::testing::PrintToString(s.decisions);
    EXPECT_EQ(s.personContactsMoving, 0) << ::testing::PrintToString(s.decisions);
    EXPECT_EQ(s.collisions, 0);
    EXPECT_EQ(occupiedNear(tmp("people_leaves_goal/out/map.bt"), {9.0, 3.0}, 0.3), 0u);
}
