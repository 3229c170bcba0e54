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

// The safety stage's parts: the collision monitor's zones, approach check and give-way, the moving-obstacle
// tracker, the safety lidar.
#include "arcnav/control/CollisionMonitor.h"
#include "arcnav/control/ObstacleTracker.h"
#include "arcnav/sim/SafetyLidar.h"
#include "arcnav/sim/World.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace arcnav;

namespace
{
    /** A wall across the x axis at \a x, from y = -1 to 1, as points every 5 cm. */
    std::vector<Eigen::Vector2d> wallAt(double x)
    {
        std::vector<Eigen::Vector2d> points;
        for (double y = -1.0; y <= 1.0 + 1e-9; y += 0.05)
            points.emplace_back(x, y);
        return points;
    }

    /** The half of a circle of \a radius round \a centre that faces \a viewer, as points every 0.1 rad. */
    std::vector<Eigen::Vector2d> visibleArc(const Eigen::Vector2d &centre, double radius, const Eigen::Vector2d &viewer)
    {
        std::vector<Eigen::Vector2d> points;
        const Eigen::Vector2d towards = viewer - centre;
        const double facing = std::atan2(towards.y(), towards.x());
        for (double a = -M_PI / 2; a <= M_PI / 2 + 1e-9; a += 0.1)
            points.push_back(centre + radius * Eigen::Vector2d(std::cos(facing + a), std::sin(facing + a)));
        return points;
    }

    control::MovingObstacle person(const Eigen::Vector2d &at, const Eigen::Vector2d &velocity)
    {
        return {7, at, velocity, 0.25};
    }

    const Pose2 origin{0.0, 0.0, 0.0};

    /** The robot, standing at the origin, under the monitor's commands (every 0.05 s, within the base's limits) for
        6 s, and a person walking from \a from at \a velocity who, at \a turnAt s, turns by \a turn rad towards the
        side the robot has stepped to; the monitor sees the person where they are. The least clearance between the
        robot and the person while the robot moves (at 0.05 m/s or faster) and over the whole run. */
    std::pair<double, double> giveWayTo(const Eigen::Vector2d &from, const Eigen::Vector2d &velocity, double turnAt,
                                        double turn, const control::CollisionMonitorParams &params)
    {
        control::CollisionMonitor monitor(params);
        Pose2 at = origin;
        VelocityCommand v;
        Eigen::Vector2d p = from, pv = velocity;
        bool turned = false;
        double whileMoving = INFINITY, overall = INFINITY;
        const double dt = 0.05;
        for (int k = 0; k < 120; ++k)
        {
            const double t = dt * k;
            if (!turned && t >= turnAt)
            {
                const double a = at.y >= 0.0 ? -turn : turn; // walking in -x: towards +y is a turn to the right
                pv = Eigen::Rotation2Dd(a) * pv;
                turned = true;
            }
            monitor.setObstacles(t, {}, {person(p, pv)});
            const VelocityCommand c = monitor.check(t, at, v, {0.0, 0.0}).command;
            v.v += std::clamp(c.v - v.v, -params.maxLinearAccel * dt, params.maxLinearAccel * dt);
            v.w += std::clamp(c.w - v.w, -params.maxAngularAccel * dt, params.maxAngularAccel * dt);
            at.yaw += 0.5 * v.w * dt;
            at.x += v.v * dt * std::cos(at.yaw);
            at.y += v.v * dt * std::sin(at.yaw);
            at.yaw += 0.5 * v.w * dt;
            p += pv * dt;
            const double clearance = (p - Eigen::Vector2d(at.x, at.y)).norm() - 0.25 - params.footprintRadius;
            overall = std::min(overall, clearance);
            if (std::abs(v.v) >= 0.05)
                whileMoving = std::min(whileMoving, clearance);
        }
        return {whileMoving, overall};
    }
} // namespace

TEST(CollisionMonitor, StopsAtAnObstacleInTheStopZoneOnlyWhenTheCommandApproachesIt)
{
    control::CollisionMonitor monitor;
    monitor.setObstacles(0.0, wallAt(0.33), {}); // 3 cm from the footprint: inside the 5 cm stop zone
    const auto forward = monitor.check(0.0, origin, {0.0, 0.0}, {0.3, 0.0});
    EXPECT_EQ(forward.action, control::MonitorAction::Stop);
    EXPECT_EQ(forward.command.v, 0.0);
    EXPECT_NEAR(forward.clearance, 0.03, 1e-9);
    EXPECT_TRUE(forward.byStatic); // the static points decided: the path follower may back out of it
    // Backing away, or turning on the spot (the round footprint does not move), is let through.
    EXPECT_EQ(monitor.check(0.1, origin, {0.0, 0.0}, {-0.2, 0.0}).action, control::MonitorAction::Pass);
    const auto turn = monitor.check(0.2, origin, {0.0, 0.0}, {0.0, 1.0});
    EXPECT_EQ(turn.action, control::MonitorAction::Pass);
    EXPECT_EQ(turn.command.w, 1.0);
    EXPECT_EQ(monitor.log().size(), 2u); // stop, then pass: each change once
}

TEST(CollisionMonitor, ApproachScalesTheCommandByTheTimeToCollision)
{
    control::CollisionMonitor monitor;
    monitor.setObstacles(0.0, wallAt(1.0), {});
    // At 0.5 m/s the stop zone (0.35 m from the centre) meets the wall after 0.65 m: 1.3 s, inside the 1.5 s horizon.
    const auto d = monitor.check(0.0, origin, {0.5, 0.0}, {0.5, 0.0});
    EXPECT_EQ(d.action, control::MonitorAction::Approach);
    EXPECT_NEAR(d.timeToCollision, 1.3, 0.051);
    EXPECT_NEAR(d.command.v, 0.5 * d.timeToCollision / 1.5, 1e-9);
    // Far away, or driving parallel to it, nothing happens.
    monitor.setObstacles(0.0, wallAt(3.0), {});
    EXPECT_EQ(monitor.check(0.0, origin, {0.5, 0.0}, {0.5, 0.0}).action, control::MonitorAction::Pass);
    monitor.setObstacles(0.0, wallAt(1.0), {});
    EXPECT_EQ(monitor.check(0.0, {0.0, 0.0, M_PI / 2}, {0.5, 0.0}, {0.5, 0.0}).action, control::MonitorAction::Pass);
}

TEST(CollisionMonitor, SlowsDownForAnObstacleInTheSlowdownZoneAhead)
{
    control::CollisionMonitor monitor;
    // A post 0.17 m ahead and 0.36 m to the side: 0.098 m from the footprint; driving past it keeps 0.06 m, out of
    // the stop zone.
    monitor.setObstacles(0.0, {{0.17, 0.36}}, {});
    const auto d = monitor.check(0.0, origin, {0.2, 0.0}, {0.2, 0.0});
    EXPECT_EQ(d.action, control::MonitorAction::Slowdown);
    EXPECT_NEAR(d.command.v, 0.1, 1e-9);
    // Behind the robot it does not slow it.
    monitor.setObstacles(0.0, {{-0.17, 0.36}}, {});
    EXPECT_EQ(monitor.check(0.0, origin, {0.2, 0.0}, {0.2, 0.0}).action, control::MonitorAction::Pass);
}

TEST(CollisionMonitor, StopsForAPersonAboutToCrossAndDrivesOnOnceThePredictionClears)
{
    control::CollisionMonitor monitor;
    // 1 m ahead and 1 m to the right, walking left at 1 m/s: it crosses the robot's way in about a second.
    monitor.setObstacles(0.0, {}, {person({1.0, -1.0}, {0.0, 1.0})});
    const auto d = monitor.check(0.0, origin, {0.5, 0.0}, {0.5, 0.0});
    EXPECT_EQ(d.action, control::MonitorAction::Stop);
    EXPECT_EQ(d.obstacle, 7);
    EXPECT_FALSE(d.byStatic);
    EXPECT_EQ(d.command.v, 0.0);
    // Without its predicted motion (standing there) the person is not in the way.
    monitor.setObstacles(0.0, {}, {person({1.0, -1.0}, {0.0, 0.0})});
    EXPECT_NE(monitor.check(0.0, origin, {0.5, 0.0}, {0.5, 0.0}).action, control::MonitorAction::Stop);
    // Once past (1 m to the left, walking away), the robot drives on at full speed.
    monitor.setObstacles(0.0, {}, {person({1.0, 1.2}, {0.0, 1.0})});
    const auto later = monitor.check(0.0, origin, {0.0, 0.0}, {0.5, 0.0});
    EXPECT_EQ(later.action, control::MonitorAction::Pass);
    EXPECT_EQ(later.command.v, 0.5);
}

TEST(CollisionMonitor, PassesAPersonWhoPausedSlowlyAndOthersAtFullSpeed)
{
    control::CollisionMonitor monitor;
    const control::CollisionMonitorParams params;
    // A person who walked and now stands 1 m ahead, 1.1 m to the left: the way passes some 0.4 m from them.
    monitor.setObstacles(0.0, {}, {person({1.0, 1.1}, {0.0, 0.0})});
    const auto d = monitor.check(0.0, origin, {0.5, 0.0}, {0.5, 0.2});
    EXPECT_EQ(d.action, control::MonitorAction::Slowdown) << d.reason;
    EXPECT_NEAR(d.command.v, params.pausedPassSpeed, 1e-9);
    EXPECT_NEAR(d.command.w, 0.2 * params.pausedPassSpeed / 0.5, 1e-9); // the same curve, slower
    // Slower commands and turns on the spot are left as they are.
    EXPECT_EQ(monitor.check(0.0, origin, {0.0, 0.0}, {0.15, 0.0}).command.v, 0.15);
    EXPECT_EQ(monitor.check(0.0, origin, {0.0, 0.0}, {0.0, 1.0}).command.w, 1.0);
    // The same person 2 m to the side, or the same place holding a static obstacle (a post the map has not caught):
    // full speed.
    monitor.setObstacles(0.0, {}, {person({1.0, 2.0}, {0.0, 0.0})});
    EXPECT_EQ(monitor.check(0.0, origin, {0.5, 0.0}, {0.5, 0.0}).command.v, 0.5);
    std::vector<Eigen::Vector2d> post;
    for (double a = 0.0; a < 2.0 * M_PI; a += 0.3)
        post.emplace_back(1.0 + 0.25 * std::cos(a), 1.1 + 0.25 * std::sin(a));
    monitor.setObstacles(0.0, post, {});
    EXPECT_EQ(monitor.check(0.0, origin, {0.5, 0.0}, {0.5, 0.0}).command.v, 0.5);
}

TEST(CollisionMonitor, PassesAPersonStandingSlowlyOnlyWhileItComesNearerToThem)
{
    // The robot 0.45 m from the footprint of someone standing beside it (a person who paused, and a possible person):
    // driving on past them along its heading it comes nearer, driving away it does not. Only the motion that comes
    // nearer is capped at the slow-pass speed; with fullSpeedAway false both are.
    for (const bool possible : {false, true})
    {
        control::MovingObstacle standing = person({0.3, 0.95}, {0.0, 0.0});
        standing.possible = possible;
        for (const bool away : {true, false})
        {
            control::CollisionMonitorParams params;
            params.fullSpeedAway = away;
            control::CollisionMonitor monitor(params);
            monitor.setObstacles(0.0, {}, {standing});
            const auto towards = monitor.check(0.0, origin, {0.5, 0.0}, {0.5, 0.0});
            EXPECT_EQ(towards.action, control::MonitorAction::Slowdown) << towards.reason;
            EXPECT_NEAR(towards.command.v, params.pausedPassSpeed, 1e-9);
            const Pose2 leaving{0.0, 0.0, -M_PI / 2}; // heading straight away from them
            const auto off = monitor.check(0.05, leaving, {0.5, 0.0}, {0.5, 0.0});
            if (away)
            {
                EXPECT_EQ(off.action, control::MonitorAction::Pass) << off.reason;
                EXPECT_EQ(off.command.v, 0.5);
            }
            else
            {
                EXPECT_EQ(off.action, control::MonitorAction::Slowdown) << off.reason;
                EXPECT_NEAR(off.command.v, params.pausedPassSpeed, 1e-9);
            }
        }
    }
}

TEST(CollisionMonitor, DrivesNoNearerThanPausedStopMarginToAPersonWhoPaused)
{
    // A person who paused 1.5 m ahead, 0.65 m to the left: the straight way passes 0.1 m from them. Driving at
    // the slow-pass speed, the robot stops before it comes within pausedStopMargin of them, and backs away; a
    // possible person there (as often a column of the building) is passed at that speed.
    const control::CollisionMonitorParams params;
    for (const bool possible : {false, true})
    {
        control::CollisionMonitor monitor;
        control::MovingObstacle standing = person({1.5, 0.65}, {0.0, 0.0});
        standing.possible = possible;
        monitor.setObstacles(0.0, {}, {standing});
        Pose2 at = origin;
        VelocityCommand v{params.pausedPassSpeed, 0.0};
        double nearest = INFINITY;
        for (int k = 0; k < 200; ++k)
        {
            const double t = 0.05 * k;
            v = monitor.check(t, at, v, {params.pausedPassSpeed, 0.0}).command;
            at.x += v.v * 0.05;
            if (v.v > 0.0)
                nearest = std::min(nearest, (Eigen::Vector2d(at.x, at.y) - standing.position_world).norm() - 0.55);
        }
        if (possible)
        {
            EXPECT_GT(at.x, 1.9); // past them
            continue;
        }
        EXPECT_EQ(v.v, 0.0);
        EXPECT_GT(nearest, params.pausedStopMargin - 0.03);
        EXPECT_EQ(monitor.check(10.0, at, {0.0, 0.0}, {-0.2, 0.0}).command.v, -0.2);
    }
}

TEST(CollisionMonitor, StandsWhileAPersonIsAtTheFootprint)
{
    // A person walking at 0.3 m/s beside the robot, 0.05 m from its footprint, the way it goes: the robot at
    // 0.5 m/s would pull away from them, and stands instead until they have walked on.
    control::CollisionMonitor monitor;
    monitor.setObstacles(0.0, {}, {person({0.0, 0.6}, {0.3, 0.0})});
    const auto along = monitor.check(0.0, origin, {0.5, 0.0}, {0.5, 0.0});
    EXPECT_EQ(along.action, control::MonitorAction::Stop) << along.reason;
    EXPECT_EQ(along.command.v, 0.0);
    // One who paused 0.05 m behind it: driving away from them does not move it either.
    monitor.setObstacles(0.0, {}, {person({-0.6, 0.0}, {0.0, 0.0})});
    EXPECT_EQ(monitor.check(0.0, origin, {0.0, 0.0}, {0.5, 0.0}).command.v, 0.0);
    // The same person walking into it from behind: it stands rather than give way.
    monitor.setObstacles(0.0, {}, {person({-0.6, 0.0}, {0.5, 0.0})});
    const auto walkedInto = monitor.check(0.0, origin, {0.0, 0.0}, {0.0, 0.0});
    EXPECT_EQ(walkedInto.command.v, 0.0) << walkedInto.reason;
    // Once they are 0.3 m off, the robot drives on.
    monitor.setObstacles(0.0, {}, {person({0.0, 0.85}, {0.3, 0.0})});
    EXPECT_GT(monitor.check(0.0, origin, {0.5, 0.0}, {0.5, 0.0}).command.v, 0.0);
}

TEST(CollisionMonitor, GivesWayToAPersonWalkingIntoTheStandingRobot)
{
    control::CollisionMonitor monitor;
    // Head-on at 1 m/s from 3 m: the standing robot would be walked into in 2.4 s.
    monitor.setObstacles(0.0, {}, {person({3.0, 0.0}, {-1.0, 0.0})});
    const auto d = monitor.check(0.0, origin, {0.0, 0.0}, {0.0, 0.0});
    ASSERT_EQ(d.action, control::MonitorAction::GiveWay) << d.reason;
    EXPECT_NE(d.command.v, 0.0);
    EXPECT_NE(d.command.w, 0.0); // out of its line, not only back along it
    // From 1.2 m no motion gets out of its way in time: the robot stands rather than move into the person.
    monitor.setObstacles(0.0, {}, {person({1.2, 0.0}, {-1.0, 0.0})});
    const auto late = monitor.check(0.0, origin, {0.0, 0.0}, {0.0, 0.0});
    EXPECT_EQ(late.action, control::MonitorAction::Stop) << late.reason;
    EXPECT_EQ(late.command.v, 0.0);
    // With a wall right behind the robot and beside it, it does not back into them.
    std::vector<Eigen::Vector2d> box = wallAt(-0.36);
    for (double x = -0.36; x <= 1.0; x += 0.05)
    {
        box.emplace_back(x, 0.36);
        box.emplace_back(x, -0.36);
    }
    monitor.setObstacles(0.0, box, {person({3.0, 0.0}, {-1.0, 0.0})});
    const auto boxed = monitor.check(0.0, origin, {0.0, 0.0}, {0.0, 0.0});
    EXPECT_EQ(boxed.action, control::MonitorAction::Stop) << boxed.reason;
    EXPECT_EQ(boxed.command.v, 0.0);
}

TEST(CollisionMonitor, ABlindRobotsHoldStopsWhateverComesAndEndsAGiveWay)
{
    control::CollisionMonitor monitor;
    // Head-on at 1 m/s from 3 m: a give-way; then the robot is blind: a stop, and the give-way is over.
    monitor.setObstacles(0.0, {}, {person({3.0, 0.0}, {-1.0, 0.0})});
    ASSERT_EQ(monitor.check(0.0, origin, {0.0, 0.0}, {0.0, 0.0}).action, control::MonitorAction::GiveWay);
    const auto blind = monitor.hold(0.05, "odometry silent");
    EXPECT_EQ(blind.action, control::MonitorAction::Stop);
    EXPECT_EQ(blind.command.v, 0.0);
    EXPECT_EQ(blind.command.w, 0.0);
    ASSERT_FALSE(monitor.log().empty());
    EXPECT_NE(monitor.log().back().find("stop (blind: odometry silent"), std::string::npos) << monitor.log().back();
    // The walker near the robot the next scan, heading across: the give-way under way is not kept on its nearness
    // (as it would be after a give-way, within the stop margin + 0.2 m).
    monitor.setObstacles(0.1, {}, {person({0.7, 0.3}, {0.0, 1.0})});
    EXPECT_NE(monitor.check(0.1, origin, {0.0, 0.0}, {0.0, 0.0}).action, control::MonitorAction::GiveWay);
}

TEST(CollisionMonitor, DoesNotDriveOnWhereAPersonWhoMayStopWouldStand)
{
    control::CollisionMonitor monitor;
    // On the way 1 m ahead, walking off it at 1 m/s: at constant velocity it is gone before the robot arrives, but
    // a person who stops there now would be driven into.
    monitor.setObstacles(0.0, {}, {person({1.0, 0.1}, {0.0, 1.0})});
    const auto d = monitor.check(0.0, origin, {0.5, 0.0}, {0.5, 0.0});
    EXPECT_EQ(d.action, control::MonitorAction::Stop) << d.reason;
    EXPECT_EQ(d.obstacle, 7);
    EXPECT_EQ(d.command.v, 0.0);
    // Once it is well off the way, the robot drives on.
    monitor.setObstacles(0.5, {}, {person({1.0, 0.9}, {0.0, 1.0})});
    EXPECT_GT(monitor.check(0.5, origin, {0.0, 0.0}, {0.5, 0.0}).command.v, 0.0);
}

TEST(CollisionMonitor, GivesWayWithAStepAsideWhenThereIsNoRoomForMore)
{
    control::CollisionMonitor monitor;
    // Head-on at 1 m/s from 3 m, walls 1.2 m to either side: any motion kept up for the whole give-way horizon
    // ends in a wall or in the person's way; a step aside, then standing, keeps clear.
    std::vector<Eigen::Vector2d> walls;
    for (double x = -1.0; x <= 3.0; x += 0.05)
    {
        walls.emplace_back(x, 1.2);
        walls.emplace_back(x, -1.2);
    }
    monitor.setObstacles(0.0, walls, {person({3.0, 0.0}, {-1.0, 0.0})});
    const auto d = monitor.check(0.0, origin, {0.0, 0.0}, {0.0, 0.0});
    ASSERT_EQ(d.action, control::MonitorAction::GiveWay) << d.reason;
    EXPECT_NE(d.command.w, 0.0);
}

TEST(CollisionMonitor, GivesWayOnlyWithAMotionThatKeepsClearOfTheMapToo)
{
    // Head-on at 1 m/s from 3 m; the give-way motion it picks in the open turns to one side.
    const control::MovingObstacle walker = person({3.0, 0.0}, {-1.0, 0.0});
    control::CollisionMonitor open;
    open.setObstacles(0.0, {}, {walker});
    const auto free = open.check(0.0, origin, {0.0, 0.0}, {0.0, 0.0});
    ASSERT_EQ(free.action, control::MonitorAction::GiveWay) << free.reason;
    ASSERT_NE(free.command.w, 0.0);
    // A desk's top on that side, which only the map has (above the scan plane, out of the camera's view): the motion
    // picked is the one picked when the sensors see the desk, not the one into it.
    const double side = free.command.w > 0.0 ? 1.0 : -1.0;
    std::vector<Eigen::Vector2d> desk;
    for (double x = -1.0; x <= 1.5; x += 0.05)
        for (double y = 0.45; y <= 1.2; y += 0.05)
            desk.emplace_back(x, side * y);
    control::CollisionMonitor seen;
    seen.setObstacles(0.0, desk, {walker});
    const auto sensed = seen.check(0.0, origin, {0.0, 0.0}, {0.0, 0.0});
    ASSERT_EQ(sensed.action, control::MonitorAction::GiveWay) << sensed.reason;
    ASSERT_FALSE(sensed.command.v == free.command.v && sensed.command.w == free.command.w);
    control::CollisionMonitor mapped;
    mapped.setObstacles(0.0, {}, {walker}, desk);
    const auto d = mapped.check(0.0, origin, {0.0, 0.0}, {0.0, 0.0});
    ASSERT_EQ(d.action, control::MonitorAction::GiveWay) << d.reason;
    EXPECT_EQ(d.command.v, sensed.command.v);
    EXPECT_EQ(d.command.w, sensed.command.w);
    // The map's points are for the give-way motions alone: a command towards the desk passes (the planner keeps the
    // path off the map's obstacles, and the live points are the sensors' word).
    control::CollisionMonitor alone;
    alone.setObstacles(0.0, {}, {}, desk);
    EXPECT_EQ(alone.check(0.0, origin, {0.0, 0.0}, {0.5, side * 1.0}).action, control::MonitorAction::Pass);
}

TEST(CollisionMonitor, GivesWayWithMoreOfTheRoomWhenNoUsualMotionKeepsClear)
{
    // Head-on at 1 m/s from 2.6 m in a corridor 0.84 m wide: forward or turning meets the person or a wall, backing at
    // half speed is caught up with within the horizon; backing at full speed keeps clear.
    std::vector<Eigen::Vector2d> walls;
    for (double x = -5.0; x <= 4.0; x += 0.05)
    {
        walls.emplace_back(x, 0.42);
        walls.emplace_back(x, -0.42);
    }
    control::CollisionMonitor monitor;
    monitor.setObstacles(0.0, walls, {person({2.6, 0.0}, {-1.0, 0.0})});
    const auto d = monitor.check(0.0, origin, {0.0, 0.0}, {0.0, 0.0});
    ASSERT_EQ(d.action, control::MonitorAction::GiveWay) << d.reason;
    EXPECT_EQ(d.command.v, -monitor.params().giveWaySpeed);
    // The motion under way is kept while it stays clear.
    const auto next = monitor.check(0.1, {-0.005, 0.0, 0.0}, {-0.1, 0.0}, {0.0, 0.0});
    ASSERT_EQ(next.action, control::MonitorAction::GiveWay) << next.reason;
    EXPECT_EQ(next.command.v, d.command.v);
    EXPECT_EQ(next.command.w, d.command.w);
}

TEST(ObstacleTracker, EstimatesTheVelocityOfAWalkingPersonFromTheVisibleSideOfItsBody)
{
    control::ObstacleTracker tracker;
    const Eigen::Vector2d viewer(0.0, -3.0), velocity(0.8, 0.0);
    for (int k = 0; k <= 20; ++k)
    {
        const double t = 0.1 * k;
        tracker.update(t, visibleArc(Eigen::Vector2d(-1.0, 0.0) + t * velocity, 0.25, viewer), viewer);
    }
    ASSERT_EQ(tracker.tracks().size(), 1u);
    const control::Track &track = tracker.tracks().front();
    EXPECT_TRUE(track.confirmed);
    EXPECT_TRUE(track.hasMoved);
    EXPECT_NEAR(track.velocity().x(), 0.8, 0.1);
    EXPECT_NEAR(track.velocity().y(), 0.0, 0.1);
    const auto moving = tracker.moving(2.5);
    ASSERT_EQ(moving.size(), 1u);
    EXPECT_NEAR(moving.front().position_world.x(), -1.0 + 2.5 * 0.8, 0.15); // predicted half a second on
}

TEST(ObstacleTracker, StandingObjectsAreNotMovingTracksAndUnseenTracksAreDropped)
{
    control::ObstacleTracker tracker;
    const Eigen::Vector2d viewer(0.0, -3.0);
    for (int k = 0; k <= 10; ++k)
    {
        std::vector<Eigen::Vector2d> points = visibleArc({-1.0, 0.0}, 0.2, viewer);
        const std::vector<Eigen::Vector2d> walker = visibleArc({1.0 + 0.1 * k, 0.0}, 0.25, viewer);
        points.insert(points.end(), walker.begin(), walker.end());
        points.push_back({3.0, 3.0}); // a lone point is noise, no cluster
        tracker.update(0.1 * k, points, viewer);
    }
    ASSERT_EQ(tracker.tracks().size(), 2u);
    EXPECT_EQ(tracker.moving(1.0).size(), 1u);
    EXPECT_GT(tracker.moving(1.0).front().position_world.x(), 1.5);
    tracker.update(1.6, {}, viewer);
    EXPECT_EQ(tracker.tracks().size(), 2u);
    tracker.update(2.2, {}, viewer);
    EXPECT_TRUE(tracker.tracks().empty());
}

TEST(ObstacleTracker, APersonSettingOffFromStandingMovesWithinItsFirstStepsAndOneWhoFidgetsStands)
{
    // Stands 3 s (its centre jittering by 3 cm, as a person shifting their weight), then walks at 1 m/s.
    control::ObstacleTracker tracker;
    const Eigen::Vector2d viewer(0.0, -3.0), spot(-1.0, 0.0), velocity(1.0, 0.0);
    std::mt19937 rng(3);
    std::normal_distribution<double> jitter(0.0, 0.03);
    double walkedWhenMoving = -1.0;
    for (int k = 0; k <= 60 && walkedWhenMoving < 0.0; ++k)
    {
        const double t = 0.1 * k, walked = std::max(0.0, t - 3.0) * velocity.norm();
        const Eigen::Vector2d at = spot + walked * velocity.normalized() + Eigen::Vector2d(jitter(rng), jitter(rng));
        tracker.update(t, visibleArc(at, 0.25, viewer), viewer);
        if (!tracker.moving(t).empty())
        {
            ASSERT_GT(t, 3.0) << "a standing person is no moving track";
            walkedWhenMoving = walked;
        }
    }
    ASSERT_GE(walkedWhenMoving, 0.0);
    // Before it has walked half a metre (0.6 m of travel alone would take till it is well on its way).
    EXPECT_LT(walkedWhenMoving, 0.45);
}

TEST(ObstacleTracker, AMovingTrackThatStandsForGoodSettlesAndMovesAgainWhenItSetsOff)
{
    // Walks 1 m at 1 m/s, stands 12 s, then walks on at 1 m/s.
    const auto run = [](double settleTime, double &walkedWhenMovingAgain)
    {
        control::ObstacleTrackerParams params;
        params.settleTime = settleTime;
        control::ObstacleTracker tracker(params);
        const Eigen::Vector2d viewer(0.0, -3.0), from(-1.0, 0.0), velocity(1.0, 0.0);
        bool movedFirst = false, settled = false;
        walkedWhenMovingAgain = -1.0;
        for (int k = 0; k <= 160 && walkedWhenMovingAgain < 0.0; ++k)
        {
            const double t = 0.1 * k;
            const double walked = std::min(t, 1.0) + std::max(0.0, t - 13.0);
            tracker.update(t, visibleArc(from + walked * velocity, 0.25, viewer), viewer);
            const bool moving = !tracker.moving(t).empty();
            movedFirst = movedFirst || (moving && t < 1.5);
            if (t > 12.5 && t <= 13.0)
                settled = !moving && tracker.tracks().size() == 1u && tracker.tracks().front().settled;
            if (t > 13.0 && moving && settled)
                walkedWhenMovingAgain = walked - 1.0;
        }
        EXPECT_TRUE(movedFirst);
        return settled;
    };
    double again = -1.0;
    EXPECT_TRUE(run(10.0, again)) << "standing 12 s, it settles";
    EXPECT_GE(again, 0.0);
    EXPECT_LT(again, 0.45) << "it moves again within its first steps";
    EXPECT_FALSE(run(1e9, again)) << "without settling it stays a moving track that stands";
}

TEST(ObstacleTracker, AWallIsNoTrack)
{
    control::ObstacleTracker tracker;
    for (int k = 0; k < 5; ++k)
        tracker.update(0.1 * k, wallAt(2.0), Eigen::Vector2d::Zero());
    EXPECT_TRUE(tracker.tracks().empty());
}

TEST(SafetyLidar, SeesAPersonAllRoundAtTheRightRange)
{
    sim::World world;
    world.floor = true;
    sim::CrossingPerson p;
    p.start_world = {0.0, -2.0};
    p.end_world = {0.0, 2.0};
    p.speed = 1.0;
    p.pingPong = false;
    world.people.push_back(p);
    sim::SafetyLidarParams params;
    params.rangeNoise = 0.0;
    sim::SafetyLidar lidar(params);
    // The robot at (-1, 0) facing east; the person at (0, -2) at t = 0: behind-right of it.
    const LaserScan s = lidar.scan(world, {-1.0, 0.0, M_PI}, 0.0);
    ASSERT_EQ(int(s.ranges.size()), params.beams);
    double nearest = INFINITY;
    int beam = -1;
    for (int i = 0; i < int(s.ranges.size()); ++i)
        if (s.ranges[i] < nearest)
        {
            nearest = s.ranges[i];
            beam = i;
        }
    EXPECT_NEAR(nearest, std::sqrt(5.0) - 0.25, 0.02);
    const double bearing = std::remainder(M_PI + s.angleMin + beam * s.angleIncrement, 2.0 * M_PI);
    EXPECT_NEAR(bearing, std::atan2(-2.0, 1.0), 0.03);
    // The floor is below the scan plane: no other return.
    int returns = 0;
    for (float r : s.ranges)
        returns += std::isfinite(r) ? 1 : 0;
    EXPECT_LT(returns, 20);
}

TEST(ObstacleTracker, TheCentreOfAStandingPersonStaysPutAsTheViewpointGoesRoundIt)
{
    control::ObstacleTracker tracker;
    for (int k = 0; k <= 30; ++k)
    {
        const double a = M_PI * k / 30.0; // half way round it, at 2 m
        const Eigen::Vector2d viewer = 2.0 * Eigen::Vector2d(std::cos(a), std::sin(a));
        tracker.update(0.1 * k, visibleArc({0.0, 0.0}, 0.25, viewer), viewer);
    }
    ASSERT_EQ(tracker.tracks().size(), 1u);
    EXPECT_LT(tracker.tracks().front().position().norm(), 0.05);
    EXPECT_NEAR(tracker.tracks().front().radius, 0.3, 0.06); // its radius, and a 5 cm margin
    EXPECT_FALSE(tracker.tracks().front().hasMoved);
    EXPECT_TRUE(tracker.moving(3.0).empty());
}

TEST(CollisionMonitor, GivesWayClearOfAPersonWhoTurnsTheWayTheRobotStepped)
{
    // Head-on at 1.3 m/s from 3.5 m; once the robot has begun to step aside, the person turns towards the side it
    // stepped to (0.2 or 0.3 rad after 1 s, 0.5 rad after 1.5 s), or walks straight on. The robot gives way clear of
    // where the person may walk, not only of their line: it is never walked into, and never moves within the stop
    // margin of them.
    const control::CollisionMonitorParams params;
    const std::vector<std::pair<double, double>> turns{{1.0, 0.0}, {1.0, 0.2}, {1.0, 0.3}, {1.5, 0.5}};
    for (const auto &[turnAt, turn] : turns)
    {
        const auto [whileMoving, overall] = giveWayTo({3.5, 0.0}, {-1.3, 0.0}, turnAt, turn, params);
        EXPECT_GT(overall, 0.0) << "a turn of " << turn << " rad after " << turnAt << " s";
        EXPECT_GE(whileMoving, params.stopMargin) << "a turn of " << turn << " rad after " << turnAt << " s";
    }
}
