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

// Regulated pure pursuit driving the simulator's differential-drive robot.
#include "arcnav/common/Error.h"
#include "arcnav/control/BlockageMonitor.h"
#include "arcnav/control/LocalObstacleGrid.h"
#include "arcnav/control/RegulatedPurePursuit.h"
#include "arcnav/sim/DepthCamera.h"
#include "arcnav/sim/DiffDriveSimulator.h"
#include "arcnav/sim/World.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

using namespace arcnav;

namespace
{
    /** East 3 m, a quarter circle of \a radius to the left, north 3 m; sampled every 5 cm. */
    Path2 cornerPath(double radius = 0.5)
    {
        Path2 path;
        for (double x = 0.0; x < 3.0; x += 0.05)
            path.push_back({x, 0.0, 0.0});
        for (double a = 0.0; a < M_PI / 2; a += 0.05 / radius)
            path.push_back({3.0 + radius * std::sin(a), radius - radius * std::cos(a), a});
        for (double y = radius; y <= 3.0 + radius + 1e-9; y += 0.05)
            path.push_back({3.0 + radius, y, M_PI / 2});
        return path;
    }

    struct Sample
    {
        double t, x, y, v;
        control::FollowStatus status;
        double remaining;
    };

    struct DriveLog
    {
        std::vector<Sample> samples;
        control::FollowStatus final = control::FollowStatus::NoPath;
        double minClearance = INFINITY;
        int blockedSteps = 0;
    };

    /** Runs the follower at 20 Hz on the simulated robot in \a world until the goal or \a timeout. */
    DriveLog drive(const sim::World &world, const Path2 &path, control::RegulatedPurePursuitParams params,
                   double timeout, bool useClearance = true)
    {
        sim::OdometryParams odometry;
        sim::DiffDriveSimulator robot(sim::DiffDriveParams(), odometry, sim::ImuParams(),
                                      Pose2{path.front().x, path.front().y, path.front().yaw}, 3);
        control::ClearanceFunction clearance;
        if (useClearance)
            clearance = [&world, &robot](double x, double y) { return world.clearance(x, y, 0.0, 1.0, robot.time()); };
        control::RegulatedPurePursuit follower(params, clearance);
        follower.setPath(path);
        DriveLog run;
        const double dt = 0.05;
        while (robot.time() < timeout)
        {
            const Pose2 pose = robot.pose();
            const VelocityCommand velocity = robot.velocity();
            const control::FollowResult r =
                follower.computeVelocity({pose.x, pose.y, pose.yaw}, {velocity.v, velocity.w}, dt);
            run.samples.push_back({robot.time(), pose.x, pose.y, velocity.v, r.status, r.remaining});
            run.minClearance = std::min(run.minClearance, world.clearance(pose.x, pose.y, 0.0, 1.0, robot.time()));
            run.final = r.status;
            run.blockedSteps += r.status == control::FollowStatus::Blocked ? 1 : 0;
            if (r.status == control::FollowStatus::GoalReached)
                break;
            robot.advance(dt, {r.command.v, r.command.w});
        }
        return run;
    }

    double crossTrackError(const Path2 &path, double x, double y)
    {
        return (control::closestPoint(path, Eigen::Vector2d(x, y), 0, path.size()).p_world - Eigen::Vector2d(x, y))
            .norm();
    }

    sim::World emptyWorld()
    {
        sim::World w;
        w.name = "empty";
        return w;
    }
} // namespace

TEST(RegulatedPurePursuit, ReachesTheGoalInAnEmptyWorldAndStaysOnThePath)
{
    const Path2 path = cornerPath();
    const DriveLog run = drive(emptyWorld(), path, control::RegulatedPurePursuitParams(), 60.0);
    ASSERT_EQ(run.final, control::FollowStatus::GoalReached);
    const Sample &last = run.samples.back();
    EXPECT_NEAR(last.x, path.back().x, 0.1);
    EXPECT_NEAR(last.y, path.back().y, 0.1);
    EXPECT_LT(last.t, 25.0); // ~7.3 m at <= 0.5 m/s
    double worst = 0.0;
    for (const Sample &s : run.samples)
        worst = std::max(worst, crossTrackError(path, s.x, s.y));
    EXPECT_LT(worst, 0.15);
}

TEST(RegulatedPurePursuit, SlowsDownInTheCurveAndOnApproach)
{
    // The pursuit arc to a carrot 0.3-0.9 m ahead is wider than the path's corner, so a tight corner is needed
    // for the arc's radius to drop below regulated_linear_scaling_min_radius (0.9 m) by much.
    auto speeds = [](double radius)
    {
        const Path2 path = cornerPath(radius);
        const DriveLog run = drive(emptyWorld(), path, control::RegulatedPurePursuitParams(), 60.0);
        EXPECT_EQ(run.final, control::FollowStatus::GoalReached);
        double straight = 0.0, corner = INFINITY, approach = 0.0;
        for (const Sample &s : run.samples)
        {
            if (s.x > 1.0 && s.x < 2.0 && std::abs(s.y) < 0.1)
                straight = std::max(straight, s.v);
            if (s.x > 2.5 && s.y < radius + 0.3) // around the corner
                corner = std::min(corner, s.v);
            if (s.remaining < 0.15 && s.status == control::FollowStatus::Following)
                approach = std::max(approach, s.v);
        }
        return std::array<double, 3>{straight, corner, approach};
    };
    const auto wide = speeds(0.5), tight = speeds(0.2);
    EXPECT_NEAR(wide[0], 0.5, 0.02);
    EXPECT_LT(wide[1], 0.45);
    EXPECT_LT(tight[1], 0.4);
    EXPECT_LT(tight[1], wide[1] - 0.03);
    EXPECT_GE(tight[1], 0.25 - 0.02); // regulated_linear_scaling_min_speed is the floor
    EXPECT_LT(wide[2], 0.2);
}

TEST(RegulatedPurePursuit, SlowsNearObstaclesThroughTheClearanceCallback)
{
    Path2 path;
    for (double x = 0.0; x <= 6.0 + 1e-9; x += 0.05)
        path.push_back({x, 0.0, 0.0});
    sim::World world = emptyWorld();
    Box crate;
    crate.name = "crate";
    crate.center_world = Eigen::Vector3d(3.0, 0.65, 0.5); // its edge is 0.4 m from the path
    crate.size = Eigen::Vector3d(1.0, 0.5, 1.0);
    world.boxes.push_back(crate);

    auto speedBesideCrate = [&](bool useClearance)
    {
        const DriveLog run = drive(world, path, control::RegulatedPurePursuitParams(), 60.0, useClearance);
        EXPECT_EQ(run.final, control::FollowStatus::GoalReached);
        EXPECT_GT(run.minClearance, 0.3); // never touched it
        double v = 0.0;
        for (const Sample &s : run.samples)
            if (s.x > 2.8 && s.x < 3.2)
                v = std::max(v, s.v);
        return v;
    };
    const double blind = speedBesideCrate(false);
    const double regulated = speedBesideCrate(true);
    EXPECT_NEAR(blind, 0.5, 0.02);
    EXPECT_LT(regulated, 0.5 * 0.4 / 0.6 + 0.02); // cost_scaling_gain * clearance / cost_scaling_dist
}

TEST(RegulatedPurePursuit, StopsForAPersonStandingInTheWayAndGoesOnWhenTheyLeave)
{
    Path2 path;
    for (double x = 0.0; x <= 6.0 + 1e-9; x += 0.05)
        path.push_back({x, 0.0, 0.0});
    sim::World world = emptyWorld();
    sim::CrossingPerson person;
    person.start_world = Eigen::Vector2d(3.0, -2.0);
    person.end_world = Eigen::Vector2d(3.0, 2.0);
    person.speed = 1.0;
    person.pingPong = false;
    person.stopAtFraction = 0.5; // stands on the path at (3, 0) from t = 2 s ...
    person.stopDuration = 8.0;   // ... until t = 10 s, then walks off
    world.people.push_back(person);

    const DriveLog run = drive(world, path, control::RegulatedPurePursuitParams(), 60.0);
    ASSERT_EQ(run.final, control::FollowStatus::GoalReached);
    EXPECT_GT(run.blockedSteps, 40);  // waited several seconds
    EXPECT_GT(run.minClearance, 0.3); // never touched the person
    // While blocked the robot comes to rest short of the person, and only moves on after they leave.
    bool stoppedBeforePerson = false;
    for (const Sample &s : run.samples)
    {
        if (s.t > 6.0 && s.t < 9.5)
        {
            EXPECT_LT(s.x, 3.0 - 0.25 - 0.3);
            EXPECT_EQ(s.status, control::FollowStatus::Blocked) << "t=" << s.t;
            stoppedBeforePerson = stoppedBeforePerson || std::abs(s.v) < 1e-6;
        }
    }
    EXPECT_TRUE(stoppedBeforePerson);
    EXPECT_GT(run.samples.back().t, 10.0);
}

TEST(RegulatedPurePursuit, RotatesInPlaceWhenThePathIsBehind)
{
    Path2 path;
    for (double x = 0.0; x >= -3.0 - 1e-9; x -= 0.05)
        path.push_back({x, 0.0, M_PI});
    path.front().yaw = 0.0; // the robot starts facing +x, away from the path
    const DriveLog run = drive(emptyWorld(), path, control::RegulatedPurePursuitParams(), 60.0);
    ASSERT_EQ(run.final, control::FollowStatus::GoalReached);
    ASSERT_GT(run.samples.size(), 3u);
    EXPECT_EQ(run.samples[1].status, control::FollowStatus::RotatingToHeading);
    EXPECT_NEAR(run.samples.back().x, -3.0, 0.1);
}

TEST(RegulatedPurePursuit, ParamsFromYamlWithNav2NamesAndErrors)
{
    const auto p = control::parseRegulatedPurePursuitParams(
        "FollowPath:\n  plugin: nav2_regulated_pure_pursuit_controller::RegulatedPurePursuitController\n"
        "  desired_linear_vel: 0.8\n  use_rotate_to_heading: false\n",
        "nav2.yaml");
    EXPECT_DOUBLE_EQ(p.desired_linear_vel, 0.8);
    EXPECT_FALSE(p.use_rotate_to_heading);
    EXPECT_DOUBLE_EQ(p.lookahead_time, 1.5); // default kept
    try
    {
        control::parseRegulatedPurePursuitParams("desired_linear_vell: 0.8\n", "nav2.yaml");
        FAIL() << "no error";
    }
    catch (const arcnav::Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("nav2.yaml:1: desired_linear_vell: unknown key"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(control::parseRegulatedPurePursuitParams("max_angular_vel: fast\n"), arcnav::Error);
}

namespace
{
    struct DepthDrive
    {
        DriveLog run;
        control::BlockageMonitor monitor{3.0};
        std::vector<control::NavigationAction> actions;
        double closestToPerson = INFINITY; // ground truth, from the robot's body edge
    };

    /** Follows \a path seeing obstacles only through the robot's depth camera (a live grid per frame, 20 Hz). */
    void driveOnDepth(const sim::World &world, const Path2 &path, double timeout, DepthDrive &out)
    {
        sim::DiffDriveSimulator robot(sim::DiffDriveParams(), sim::OdometryParams(), sim::ImuParams(),
                                      Pose2{path.front().x, path.front().y, path.front().yaw}, 3);
        sim::DepthCameraParams cameraParams;
        cameraParams.intrinsics = sim::CameraIntrinsics::d455Downscaled();
        const sim::DepthCamera camera(cameraParams);
        const Eigen::Isometry3d T_base_optical = sim::cameraMount(0.2, 0.0, 0.25);
        control::LocalObstacleGrid grid;
        control::RegulatedPurePursuit follower(control::RegulatedPurePursuitParams(), grid.clearanceFunction());
        follower.setPath(path);
        const double dt = 0.05;
        while (robot.time() < timeout)
        {
            const DepthImage image = camera.render(world, robot.T_world_base() * T_base_optical, robot.time());
            const auto &k = cameraParams.intrinsics;
            grid.clear();
            grid.addDepthImage(image.metres.data(), image.width, image.height, k.fx, k.fy, k.cx, k.cy,
                               robot.T_world_base() * T_base_optical);
            const Pose2 pose = robot.pose();
            const VelocityCommand velocity = robot.velocity();
            const control::FollowResult r =
                follower.computeVelocity({pose.x, pose.y, pose.yaw}, {velocity.v, velocity.w}, dt);
            out.run.samples.push_back({robot.time(), pose.x, pose.y, velocity.v, r.status, r.remaining});
            out.run.final = r.status;
            out.closestToPerson =
                std::min(out.closestToPerson, world.clearance(pose.x, pose.y, 0.0, 1.0, robot.time()) - 0.3);
            const control::NavigationAction action = out.monitor.update(robot.time(), r.status);
            out.actions.push_back(action);
            if (action == control::NavigationAction::Done)
                break;
            if (action == control::NavigationAction::Replan)
                out.monitor.resetAfterReplan(); // no planner here: the caller would plan again now
            robot.advance(dt, {r.command.v, r.command.w});
        }
    }

    sim::World personStandingOnThePath(double stopDuration)
    {
        sim::World world;
        world.name = "person";
        sim::CrossingPerson person;
        person.start_world = Eigen::Vector2d(3.0, -2.0);
        person.end_world = Eigen::Vector2d(3.0, 2.0);
        person.pingPong = false;
        person.stopAtFraction = 0.5; // on the path at (3, 0) from t = 2 s
        person.stopDuration = stopDuration;
        world.people.push_back(person);
        return world;
    }

    Path2 straightPath()
    {
        Path2 path;
        for (double x = 0.0; x <= 6.0 + 1e-9; x += 0.05)
            path.push_back({x, 0.0, 0.0});
        return path;
    }
} // namespace

TEST(LocalObstacleGrid, ClearanceFromADepthFrameMatchesTheGeometry)
{
    sim::World world; // with the floor: floor returns must not count as obstacles
    Box box;
    box.center_world = Eigen::Vector3d(2.5, 0.0, 0.5); // near face at x = 2
    box.size = Eigen::Vector3d(1.0, 2.0, 1.0);
    world.boxes.push_back(box);
    sim::DepthCameraParams params;
    params.intrinsics = sim::CameraIntrinsics::d455Downscaled();
    const sim::DepthCamera camera(params);
    const Eigen::Isometry3d T_world_optical = sim::cameraMount(0.2, 0.0, 0.25);
    const DepthImage image = camera.render(world, T_world_optical);
    const auto &k = params.intrinsics;

    control::LocalObstacleGrid grid;
    grid.addDepthImage(image.metres.data(), image.width, image.height, k.fx, k.fy, k.cx, k.cy, T_world_optical);
    EXPECT_GT(grid.size(), 10u);
    EXPECT_NEAR(grid.clearance(0.0, 0.0), 2.0, 0.06);
    EXPECT_NEAR(grid.clearance(1.7, 0.0), 0.3, 0.06);
    EXPECT_NEAR(grid.clearance(1.7, 0.5), 0.3, 0.06);
    EXPECT_NEAR(grid.clearance(-5.0, 0.0), 2.0, 1e-12); // nothing within the search radius

    sim::World floorOnly;
    control::LocalObstacleGrid empty;
    const DepthImage floorImage = camera.render(floorOnly, T_world_optical);
    empty.addDepthImage(floorImage.metres.data(), floorImage.width, floorImage.height, k.fx, k.fy, k.cx, k.cy,
                        T_world_optical);
    EXPECT_EQ(empty.size(), 0u);
}

TEST(RegulatedPurePursuit, SeesAPersonInTheLiveDepthFramesWaitsAndGoesOnWhenTheyLeave)
{
    DepthDrive d;
    driveOnDepth(personStandingOnThePath(4.0), straightPath(), 40.0, d); // stands from t = 2 s to t = 6 s
    ASSERT_EQ(d.run.final, control::FollowStatus::GoalReached);
    EXPECT_EQ(d.monitor.waits(), 1);
    EXPECT_EQ(d.monitor.replans(), 0); // cleared before the 3 s timeout
    EXPECT_GT(d.closestToPerson, 0.0); // never touched
    ASSERT_EQ(d.monitor.log().size(), 2u);
    EXPECT_NE(d.monitor.log()[0].find("blocked ahead, waiting"), std::string::npos);
    EXPECT_NE(d.monitor.log()[1].find("path clear again"), std::string::npos);
}

TEST(RegulatedPurePursuit, PersonWhoStaysInTheWayMakesTheMonitorAskForAReplanAfterTheTimeout)
{
    DepthDrive d;
    driveOnDepth(personStandingOnThePath(INFINITY), straightPath(), 12.0, d);
    EXPECT_EQ(d.run.final, control::FollowStatus::Blocked);
    EXPECT_GT(d.closestToPerson, 0.0);
    // Each wait ends in a replan after 3 s, after which (no planner here) the next wait starts; the last is running.
    EXPECT_GE(d.monitor.replans(), 2);
    EXPECT_EQ(d.monitor.waits(), d.monitor.replans() + 1);
    const auto firstReplan = std::find(d.actions.begin(), d.actions.end(), control::NavigationAction::Replan);
    ASSERT_NE(firstReplan, d.actions.end());
    const std::size_t i = static_cast<std::size_t>(firstReplan - d.actions.begin());
    const auto firstWait = std::find(d.actions.begin(), d.actions.end(), control::NavigationAction::Wait);
    const std::size_t w = static_cast<std::size_t>(firstWait - d.actions.begin());
    EXPECT_NEAR(d.run.samples[i].t - d.run.samples[w].t, 3.0, 0.051);
}

TEST(BlockageMonitor, AFlickeringBlockageIsOneWaitAndTheRobotResumesOnlyAfterTheResumeDelay)
{
    using control::FollowStatus;
    using control::NavigationAction;
    control::BlockageMonitor monitor(3.0, 0.5);
    EXPECT_EQ(monitor.update(0.0, FollowStatus::Following), NavigationAction::Continue);
    EXPECT_EQ(monitor.update(1.0, FollowStatus::Blocked), NavigationAction::Wait);
    // Clear for 0.2 s, blocked again: still the same wait, and the robot holds still meanwhile.
    EXPECT_EQ(monitor.update(1.1, FollowStatus::Following), NavigationAction::Wait);
    EXPECT_EQ(monitor.update(1.3, FollowStatus::Following), NavigationAction::Wait);
    EXPECT_EQ(monitor.update(1.4, FollowStatus::Blocked), NavigationAction::Wait);
    EXPECT_EQ(monitor.waits(), 1);
    // Clear for 0.5 s: go on.
    EXPECT_EQ(monitor.update(1.5, FollowStatus::Following), NavigationAction::Wait);
    EXPECT_EQ(monitor.update(1.8, FollowStatus::Following), NavigationAction::Wait);
    EXPECT_EQ(monitor.update(2.0, FollowStatus::Following), NavigationAction::Continue);
    EXPECT_EQ(monitor.waits(), 1);
    EXPECT_EQ(monitor.replans(), 0);
    // The timeout counts from the first blocked step of a wait, through short clear spells.
    EXPECT_EQ(monitor.update(5.0, FollowStatus::Blocked), NavigationAction::Wait);
    EXPECT_EQ(monitor.update(6.0, FollowStatus::Following), NavigationAction::Wait);
    EXPECT_EQ(monitor.update(6.2, FollowStatus::Blocked), NavigationAction::Wait);
    EXPECT_EQ(monitor.update(8.0, FollowStatus::Blocked), NavigationAction::Replan);
    EXPECT_EQ(monitor.waits(), 2);
    EXPECT_EQ(monitor.replans(), 1);
    EXPECT_THROW(control::BlockageMonitor(3.0, -0.1), std::invalid_argument);
    EXPECT_THROW(control::BlockageMonitor(NAN), std::invalid_argument);
}

namespace
{
    /** A straight path along y = 0 with a bend: from x = 2 it turns left onto the line y = x - 2. */
    Path2 bentPath()
    {
        Path2 path;
        for (double x = 0.0; x < 2.0; x += 0.05)
            path.push_back({x, 0.0, 0.0});
        for (double s = 0.0; s <= 3.0 + 1e-9; s += 0.05)
            path.push_back({2.0 + s / std::sqrt(2.0), s / std::sqrt(2.0), M_PI / 4});
        return path;
    }
} // namespace

TEST(RegulatedPurePursuit, PathCheckSeesAnObstacleOnThePathAtAnySpeedAndPassesOneBesideIt)
{
    // A post on the path 0.9 m ahead of a robot at rest: the arc check at the approach-free cruise speed reaches
    // 0.5 m (1 s) and misses it; the path check looks desired_linear_vel * 2 s = 1 m along the path and sees it.
    auto postAt = [](double x, double y)
    { return [x, y](double px, double py) { return std::max(0.0, std::hypot(px - x, py - y) - 0.1); }; };
    control::RegulatedPurePursuitParams arc;
    control::RegulatedPurePursuitParams along = arc;
    along.collision_check_along_path = true;
    along.max_allowed_time_to_collision_up_to_carrot = 2.0;
    const Path2 path = bentPath();
    {
        control::RegulatedPurePursuit follower(arc, postAt(1.3, 0.0));
        follower.setPath(path);
        EXPECT_NE(follower.computeVelocity({0.0, 0.0, 0.0}, {0.0, 0.0}, 0.05).status, control::FollowStatus::Blocked);
    }
    {
        control::RegulatedPurePursuit follower(along, postAt(1.3, 0.0));
        follower.setPath(path);
        EXPECT_EQ(follower.computeVelocity({0.0, 0.0, 0.0}, {0.0, 0.0}, 0.05).status, control::FollowStatus::Blocked);
        // ... and still while the robot stops (the path check does not shrink with the speed).
        EXPECT_EQ(follower.computeVelocity({0.0, 0.0, 0.0}, {0.5, 0.0}, 0.05).status, control::FollowStatus::Blocked);
    }
    // A post 0.45 m beside the path after the bend, straight ahead of the robot's heading before it: the path
    // check passes it (the robot turns before it gets there).
    {
        control::RegulatedPurePursuit follower(along, postAt(2.7, 0.0));
        follower.setPath(path);
        EXPECT_NE(follower.computeVelocity({1.9, 0.0, 0.0}, {0.5, 0.0}, 0.05).status, control::FollowStatus::Blocked);
    }
}

TEST(RegulatedPurePursuit, ReleaseMarginKeepsTheRobotStoppedUntilTheObstacleIsClearlyOutOfTheWay)
{
    double postY = 0.0;
    const control::ClearanceFunction post = [&postY](double px, double py)
    { return std::max(0.0, std::hypot(px - 0.8, py - postY) - 0.1); };
    control::RegulatedPurePursuitParams params;
    params.collision_check_along_path = true;
    params.max_allowed_time_to_collision_up_to_carrot = 2.0; // 1 m along the path
    params.collision_release_margin = 0.1;
    control::RegulatedPurePursuit follower(params, post);
    follower.setPath(bentPath());
    EXPECT_EQ(follower.computeVelocity({0.0, 0.0, 0.0}, {0.0, 0.0}, 0.05).status, control::FollowStatus::Blocked);
    // 0.45 m off the path the post clears the footprint (0.3 + 0.1 post radius) but not the release margin.
    postY = 0.45;
    EXPECT_EQ(follower.computeVelocity({0.0, 0.0, 0.0}, {0.0, 0.0}, 0.05).status, control::FollowStatus::Blocked);
    postY = 0.55;
    EXPECT_EQ(follower.computeVelocity({0.0, 0.0, 0.0}, {0.0, 0.0}, 0.05).status, control::FollowStatus::Following);
    // Once moving, the plain footprint applies again.
    postY = 0.45;
    EXPECT_EQ(follower.computeVelocity({0.0, 0.0, 0.0}, {0.0, 0.0}, 0.05).status, control::FollowStatus::Following);
    EXPECT_EQ(control::parseRegulatedPurePursuitParams("collision_release_margin: 0.2\ncollision_check_along_path: "
                                                       "true\n")
                  .collision_release_margin,
              0.2);
}
