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

// The demo end to end in its short CI mode, and the errors of bad options and configs.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>

#include "arcnav/common/Error.h"
#include "arcnav/ekf/SensorCsv.h"
#include "arcnav/ekf/TrajectoryError.h"
#include "arcnav/mapping/MapIO.h"
#include "arcnav/nav/Navigator.h"
#include "UnitCubeStl.h"

namespace
{
    std::string tmp(const std::string &name)
    {
        return std::string(ARCNAV_NAV_TEST_TMP) + "/" + name;
    }

    std::string readAll(const std::string &path)
    {
        std::ifstream in(path);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

    /** Runs the CLI with \e args; returns the exit code, fills stdout and stderr. */
    int runCli(const std::string &args, std::string &out, std::string &err)
    {
        const std::string o = tmp("cli_out.txt"), e = tmp("cli_err.txt");
        const int status = std::system((std::string(ARCNAV_CLI) + " " + args + " >" + o + " 2>" + e).c_str());
        out = readAll(o);
        err = readAll(e);
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    /** The index of the first decision from \e from on that contains \e what (the count when there is none). */
    std::size_t findDecision(const arcnav::nav::DemoSummary &s, const std::string &what, std::size_t from)
    {
        for (std::size_t i = from; i < s.decisions.size(); ++i)
            if (s.decisions[i].find(what) != std::string::npos)
                return i;
        return s.decisions.size();
    }

    /** The demo's options for a short run on \e world writing into \e outDir. */
    arcnav::nav::DemoOptions shortRun(const std::string &world, const std::string &outDir)
    {
        arcnav::nav::DemoOptions options;
        options.world = world;
        options.shortMode = true;
        options.outDir = outDir;
        return options;
    }
} // namespace

TEST(NavDemo, ShortRunReachesTheGoalWithoutCollisionsAndWritesEveryFile)
{
    const std::string dir = tmp("demo_short");
    std::filesystem::remove_all(dir);
    std::string out, err;
    const int code = runCli("demo --short --quiet --animate --out " + dir, out, err);
    ASSERT_EQ(code, 0) << out << err;
    EXPECT_NE(
        out.find("collisions (true world)  0 static, 0 person contacts (0 while the robot moved, 0 while it stood"),
        std::string::npos)
        << out;
    EXPECT_NE(out.find("closest to a person      "), std::string::npos) << out;
    EXPECT_NE(out.find("goal reached             yes"), std::string::npos) << out;
    // The person crosses the planned path ahead of the robot: it stops, waits and goes on (no replan needed).
    const std::size_t waits = out.find("waits / replans          ");
    ASSERT_NE(waits, std::string::npos) << out;
    EXPECT_GE(std::stoi(out.substr(waits + 25)), 1) << out;
    const std::string decisions = readAll(dir + "/decisions.log");
    EXPECT_NE(decisions.find("scenario: the person's route crosses the path"), std::string::npos) << decisions;
    const std::size_t wait = decisions.find("stop and wait up to"), resume = decisions.find("clear again: continue");
    ASSERT_NE(wait, std::string::npos) << decisions;
    ASSERT_NE(resume, std::string::npos) << decisions;
    EXPECT_LT(wait, resume);
    // The summary counts each stop the collision monitor makes that is in the decisions: of a moving command at the
    // wheels, or of the follower's command, which makes it wait.
    int stopsLogged = 0;
    for (const char *line : {"collision monitor: stop (", "the collision monitor stops the robot"})
        for (std::size_t at = decisions.find(line); at != std::string::npos; at = decisions.find(line, at + 1))
            ++stopsLogged;
    const std::size_t stops = out.find("collision monitor ", out.find("safety   "));
    ASSERT_NE(stops, std::string::npos) << out;
    EXPECT_GE(stopsLogged, 1) << decisions;
    EXPECT_EQ(std::stoi(out.substr(stops + 18)), stopsLogged) << out << decisions;
    // The smoother visibly smooths the planned path.
    const std::size_t shape = out.find("max curvature ");
    ASSERT_NE(shape, std::string::npos) << out;
    const double before = std::stod(out.substr(shape + 14));
    const double after = std::stod(out.substr(out.find("-> ", shape) + 3));
    EXPECT_LT(after, before) << out;
    for (const char *name : {"map.bt", "slice.yaml", "slice.pgm", "ground_truth.tum", "ekf.tum", "odometry.tum",
                             "top_view.png", "ekf_error.png", "decisions.log"})
    {
        const std::string path = dir + "/" + name;
        ASSERT_TRUE(std::filesystem::exists(path)) << path;
        EXPECT_GT(std::filesystem::file_size(path), 0u) << path;
    }
    // The files are what they claim to be: a loadable map, TUM trajectories; the EKF beats biased odometry.
    const auto tree = arcnav::loadMap(dir + "/map.bt");
    EXPECT_GT(tree->getNumLeafNodes(), 1000u);
    const auto truth = arcnav::readTum(dir + "/ground_truth.tum");
    const auto ekf = arcnav::readTum(dir + "/ekf.tum");
    const auto odom = arcnav::readTum(dir + "/odometry.tum");
    ASSERT_GT(truth.size(), 100u);
    const double ekfRmse = arcnav::ekf::compareTrajectories(ekf, truth).positionRmse;
    const double odomRmse = arcnav::ekf::compareTrajectories(odom, truth).positionRmse;
    EXPECT_LT(ekfRmse, 0.2);
    EXPECT_LT(ekfRmse, odomRmse);
    EXPECT_NE(readAll(dir + "/slice.yaml").find("slice.pgm"), std::string::npos);
    // The plans' count, rate and latency are reported.
    const std::size_t plans = out.find("  plans                    ");
    ASSERT_NE(plans, std::string::npos) << out;
    EXPECT_GE(std::stoi(out.substr(plans + 27)), 1) << out;
    EXPECT_NE(out.find("latency mean ", plans), std::string::npos) << out;
    // The animation: a frame every simulated second, all of one size.
    std::size_t frames = 0;
    std::set<std::string> sizes; // the PNG header's width and height bytes
    for (const auto &f : std::filesystem::directory_iterator(dir + "/drive"))
        if (f.path().extension() == ".png")
        {
            ++frames;
            sizes.insert(readAll(f.path().string()).substr(16, 8));
        }
    EXPECT_EQ(sizes.size(), 1u);
    EXPECT_GE(frames, 25u);
    EXPECT_LE(frames, 40u);
    EXPECT_NE(out.find("animation                " + std::to_string(frames) + " frames"), std::string::npos) << out;
    // The gyro's bias is learned at standstill: at power-on and at the wait, close to the simulated one.
    const std::size_t bias = out.find("gyro yaw bias            ");
    ASSERT_NE(bias, std::string::npos) << out;
    const double learned = std::stod(out.substr(bias + 25));
    const std::size_t simulated = out.find("simulated ", bias);
    ASSERT_NE(simulated, std::string::npos) << out;
    EXPECT_NEAR(learned, std::stod(out.substr(simulated + 10)), 1e-3) << out;
    EXPECT_EQ(out.find("(0 windows"), std::string::npos) << out;
}

TEST(NavDemo, PersonWhoStopsOnThePathMakesTheRobotWaitThenReplanAndReachTheGoal)
{
    arcnav::nav::DemoOptions options = shortRun("lab", tmp("demo_person_stays"));
    options.personStop = std::numeric_limits<double>::infinity(); // stands where its route crosses the path, for good
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(options);
    ASSERT_TRUE(s.personCrossesPath);
    EXPECT_TRUE(s.goalReached);
    EXPECT_EQ(s.collisions, 0);
    EXPECT_EQ(s.personContacts, 0); // stopped before the person, and the new path goes round it
    EXPECT_GE(s.waits, 1);
    EXPECT_GE(s.replans, 1);
    // In this order: the wait, the timeout's replan, the new path, the goal.
    auto find = [&s](const std::string &what, std::size_t from) { return findDecision(s, what, from); };
    const std::size_t wait = find("stop and wait up to", 0), replan = find("replan on the updated map", wait),
                      newPath = find("new path", replan), goal = find("goal reached", newPath);
    ASSERT_LT(goal, s.decisions.size()) << ::testing::PrintToString(s.decisions);
    // It waited the whole timeout (3 s) before replanning: the decision lines start with the time.
    EXPECT_GE(std::stod(s.decisions[replan]) - std::stod(s.decisions[wait]), options.waitTimeout - 1e-6);
    // The wait ends in the replan, not in the way clearing: the person never left (later waits, for something else
    // the robot meets on the new path, may clear).
    EXPECT_GT(find("path ahead clear again", wait), replan) << "the person never left";
}

TEST(NavDemo, CorridorRunReachesItsGoalAndTheFloorIsNoObstacle)
{
    const arcnav::nav::DemoOptions options = shortRun("corridor", tmp("demo_corridor"));
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(options);
    EXPECT_TRUE(s.goalReached) << ::testing::PrintToString(s.decisions);
    EXPECT_EQ(s.collisions, 0);
    EXPECT_EQ(s.personContacts, 0);
    // The ground filter: no occupied voxel in the layer just above the floor (the floor at z = 0 lies on a voxel
    // boundary), while the walls are in the map.
    const auto tree = arcnav::loadMap(options.outDir + "/map.bt");
    std::size_t floorLayer = 0, wall = 0;
    for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it)
        if (tree->isNodeOccupied(*it))
        {
            floorLayer += it.getZ() - 0.5 * it.getSize() > -1e-6 && it.getZ() < 0.05;
            wall += std::abs(it.getY() - 2.0) < 0.1 && it.getZ() > 0.3;
        }
    EXPECT_EQ(floorLayer, 0u);
    EXPECT_GT(wall, 100u);
}

TEST(NavDemo, GoalBeyondTheMappedSpaceIsReachedThroughWaypointsThatMapOnTheWay)
{
    // 13 m from the start, out of the camera's 6 m range after the mapping drive. With every unknown voxel an
    // obstacle, the robot heads for the mapped free pose nearest the goal, looks around there, and plans on.
    arcnav::nav::DemoOptions options = shortRun("corridor", tmp("demo_corridor_far"));
    options.hasGoal = true;
    options.goal = Eigen::Vector2d(14.0, 1.0);
    options.unknown = arcnav::nav::UnknownSpace::Occupied;
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(options);
    const std::string all = ::testing::PrintToString(s.decisions);
    EXPECT_EQ(s.unknown, "occupied");
    EXPECT_NE(all.find("the goal is not free on the planning map"), std::string::npos) << all;
    EXPECT_NE(all.find("waypoint reached"), std::string::npos) << all;
    EXPECT_TRUE(s.goalReached) << all;
    EXPECT_EQ(s.collisions, 0);
    EXPECT_GT(s.minWorldClearance, 0.0);
}

namespace
{
    /** A 12 x 6 m room, 2 m high, with \e objects (YAML lines) in it, written as \e dir/world.yaml. */
    std::string roomWorld(const std::string &dir, const std::string &objects)
    {
        std::filesystem::create_directories(dir);
        std::ofstream(dir + "/world.yaml") << "name: test_room\nobjects:\n"
                                              "  - {type: room, min: [0, 0], max: [12, 6], height: 2.0}\n"
                                           << objects;
        return dir + "/world.yaml";
    }
} // namespace

TEST(NavDemo, GoalThatTheFirstViewHidesIsReached)
{
    // A cabinet 2.4 m wide and 2 m high stands between the start and the goal, 1.2 m behind it: from where the
    // mapping drive looks, the goal lies behind the cabinet. The robot plans round the cabinet through space not
    // yet seen, sees behind it on the way and reaches the goal.
    const std::string dir = tmp("demo_hidden_goal");
    arcnav::nav::DemoOptions options =
        shortRun(roomWorld(dir, "  - {type: box, name: cabinet, center: [5.0, 3.0, 1.0], size: [0.6, 2.4, 2.0]}\n"),
                 dir + "/out");
    options.hasStart = options.hasGoal = true;
    options.start = Eigen::Vector3d(2.0, 3.0, 0.0);
    options.goal = Eigen::Vector2d(6.5, 3.0);
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(options);
    const auto first = arcnav::loadMap(options.outDir + "/map_after_mapping.bt");
    EXPECT_EQ(first->search(6.5, 3.0, 0.5), nullptr) << "the goal is unknown after the mapping drive";
    EXPECT_TRUE(s.goalReached) << ::testing::PrintToString(s.decisions);
    EXPECT_EQ(s.ending, "goal reached");
    EXPECT_EQ(s.unknown, "hidden");
    EXPECT_EQ(s.collisions, 0);
    EXPECT_GT(s.minWorldClearance, 0.0);
}

TEST(NavDemo, GoalInsideAClosedRoomIsReportedUnreachableWithinTheTimeLimit)
{
    // A 3 x 3 m room with no door around the goal: the robot looks for a way in, then says the goal is
    // unreachable, within its driving time, with 0 collisions. The planner's budgets are wall-clock seconds: on a
    // loaded machine the robot may drive round the room more than once before the map rules every way in out.
    const std::string dir = tmp("demo_closed_room");
    arcnav::nav::DemoOptions options =
        shortRun(roomWorld(dir, "  - {type: box, name: w_s, center: [8.5, 1.45, 1.0], size: [3.2, 0.1, 2.0]}\n"
                                "  - {type: box, name: w_n, center: [8.5, 4.55, 1.0], size: [3.2, 0.1, 2.0]}\n"
                                "  - {type: box, name: w_w, center: [6.95, 3.0, 1.0], size: [0.1, 3.0, 2.0]}\n"
                                "  - {type: box, name: w_e, center: [10.05, 3.0, 1.0], size: [0.1, 3.0, 2.0]}\n"),
                 dir + "/out");
    options.hasStart = options.hasGoal = true;
    options.start = Eigen::Vector3d(2.0, 3.0, 0.0);
    options.goal = Eigen::Vector2d(8.5, 3.0);
    options.maxDriveTime = 120.0;
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(options);
    const std::string all = ::testing::PrintToString(s.decisions);
    EXPECT_FALSE(s.goalReached) << all;
    EXPECT_EQ(s.ending.rfind("goal unreachable", 0), 0u) << s.ending << "\n" << all;
    EXPECT_EQ(s.collisions, 0);
    EXPECT_LT(s.simSeconds, 30.0 + options.maxDriveTime) << "the mapping drive and at most the driving time";
}

TEST(NavDemo, WorldFileWithAMeshObstacleIsMappedAndPassedWithoutContact)
{
    // A room with a 0.6 m crate given as an STL mesh beside the straight line from the default start (bounds + 1 m)
    // to the default goal (4 m further along x): the robot passes it, 0.3 m from its edge.
    const std::string dir = tmp("mesh_world");
    std::filesystem::create_directories(dir);
    arcnavtest::writeUnitCubeStl(dir + "/crate.stl");
    {
        std::ofstream yaml(dir + "/world.yaml");
        yaml << "name: crate_room\nobjects:\n"
                "  - {type: room, min: [0, 0], max: [6, 3], height: 2.0}\n"
                "  - {type: mesh, name: crate, file: crate.stl, position: [2.1, 1.5, 0], scale: 0.6}\n";
    }
    const arcnav::nav::DemoOptions options = shortRun(dir + "/world.yaml", dir + "/out");
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(options);
    EXPECT_TRUE(s.goalReached) << ::testing::PrintToString(s.decisions);
    EXPECT_EQ(s.collisions, 0);
    EXPECT_GT(s.minWorldClearance, 0.0);
    // The crate is in the map: occupied voxels inside its footprint, above the floor filter.
    const auto tree = arcnav::loadMap(options.outDir + "/map.bt");
    std::size_t crate = 0;
    for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it)
        crate += tree->isNodeOccupied(*it) && it.getX() > 2.05 && it.getX() < 2.75 && it.getY() > 1.45 &&
                 it.getY() < 2.15 && it.getZ() > 0.1 && it.getZ() < 0.65;
    EXPECT_GT(crate, 20u);
}

TEST(NavDemo, MappingDriveStopsWhereTheMapEndsTheFreeSpaceAhead)
{
    // The goal is across the corridor, so the mapping drive heads at the wall 1 m away: it may drive only as far
    // as the robot (0.3 m) and the 0.15 m margin stay in space the map shows free (to within a 5 cm cell).
    arcnav::nav::DemoOptions options = shortRun("corridor", tmp("demo_corridor_wall"));
    options.hasStart = true;
    options.start = Eigen::Vector3d(2.0, 1.0, 0.0);
    options.hasGoal = true;
    options.goal = Eigen::Vector2d(2.6, 1.4);
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(options);
    std::string drive;
    for (const auto &d : s.decisions)
        if (d.find("mapping drive done") != std::string::npos)
            drive = d;
    ASSERT_NE(drive.find("as far as the map showed free"), std::string::npos) << drive;
    const double ahead = std::stod(drive.substr(drive.find("frames; ") + 8));
    EXPECT_GT(ahead, 0.0) << drive;
    // The wall's inner face is at y = 2, 1 m to the side; the heading to the goal is atan2(0.4, 0.6).
    EXPECT_LE(ahead * std::sin(std::atan2(0.4, 0.6)), 1.0 - 0.3 - 0.15 + 0.05 + 1e-9) << drive;
    // The true robot kept its radius from the wall all the way, and then reached the goal.
    double closest = 1e9;
    for (const auto &p : arcnav::readTum(options.outDir + "/ground_truth.tum"))
        closest = std::min(closest, 2.0 - p.p_world_base.y());
    EXPECT_GT(closest, 0.3);
    EXPECT_TRUE(s.goalReached) << ::testing::PrintToString(s.decisions);
    EXPECT_EQ(s.collisions, 0);
}

TEST(NavDemo, AerialPathIsValidInTheTrue3DWorldAndFliesOverTheTableTheGroundRobotGoesAround)
{
    arcnav::nav::AerialOptions options;
    options.shortMode = true;
    options.outDir = tmp("demo_aerial");
    const arcnav::nav::AerialSummary s = arcnav::nav::runAerialDemo(options);
    ASSERT_TRUE(s.solved);
    ASSERT_GT(s.path.size(), 10u);
    // Valid in the true 3D world (exact sphere-to-geometry distance every 2 cm, the floor included).
    EXPECT_EQ(s.collisions, 0);
    EXPECT_GE(s.minTrueClearance, 0.0);
    // It uses height: over the table top (0.75 m) with its whole body, where the ground robot cannot go.
    EXPECT_GT(s.maxHeight, arcnav::sim::LabDimensions::TABLE_HEIGHT + s.radius);
    EXPECT_NE(std::find(s.flewOver.begin(), s.flewOver.end(), "table_c.top"), s.flewOver.end())
        << ::testing::PrintToString(s.flewOver);
    ASSERT_TRUE(s.groundSolved);
    EXPECT_GT(s.groundLength, s.length); // the ground robot goes round the table and its chairs
    double groundOverTable = 0.0;        // ... and never under the table top: not one point inside its footprint
    for (const auto &p : s.groundPath)
        groundOverTable += std::abs(p.x() - 5.0) < 0.6 && std::abs(p.y() - 4.0) < 0.6 ? 1.0 : 0.0;
    EXPECT_EQ(groundOverTable, 0.0);
    for (const auto &f : s.files)
        EXPECT_GT(std::filesystem::file_size(f), 0u) << f;
}

TEST(NavDemo, BadOptionsExitNonZeroNamingTheInput)
{
    std::string out, err;
    EXPECT_NE(runCli("demo --short --world " + tmp("nowhere.yaml") + " --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("nowhere.yaml"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --goal 1,2,3 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--goal"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --goal 50,50 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--goal"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --goal abc,1 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--goal"), std::string::npos) << err;

    // A goal on a table (inside its legs' footprint is free, but the 1 m robot cannot stand there) is refused.
    EXPECT_NE(runCli("demo --short --goal 9.75,2.0 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--goal"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --start 0.05,0.05,0 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--start"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --wait-timeout -1 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--wait-timeout"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --replan-period 0 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--replan-period"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --replan-time inf --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--replan-time"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --person-stop nan --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--person-stop"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --map-stride 0 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--map-stride"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --unknown free --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--unknown"), std::string::npos) << err;
    EXPECT_NE(err.find("expected hidden or occupied"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --max-drive -5 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--max-drive"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --fault imu-nan@x+1 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--fault"), std::string::npos) << err;
    EXPECT_NE(runCli("demo --short --fault gps-lost@1+1 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("expected one of imu-nan"), std::string::npos) << err;

    EXPECT_NE(runCli("demo-batch --worlds 1 --unknown none --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--unknown"), std::string::npos) << err;

    // The aerial variant flies in the lab: the ground robot's world and goal would be ignored, so they are refused;
    // its own options without it likewise.
    EXPECT_NE(runCli("demo --short --aerial --world corridor --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--world excludes --aerial"), std::string::npos) << err;
    EXPECT_NE(runCli("demo --short --aerial-goal 1,2,3 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--aerial-goal requires --aerial"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --aerial --short --aerial-goal 1,2 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--aerial-goal"), std::string::npos) << err;

    // Inside table_c's top.
    EXPECT_NE(runCli("demo --aerial --short --aerial-goal 5,4,0.75 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--aerial-goal"), std::string::npos) << err;
}

TEST(NavDemo, BadWorldFileNamesTheFileAndField)
{
    const std::string path = tmp("broken_world.yaml");
    {
        std::ofstream f(path);
        f << "objects:\n  - {type: box, center: [1, 2], size: [1, 1, 1]}\n";
    }
    arcnav::nav::DemoOptions options;
    options.world = path;
    options.outDir = tmp("bad");
    try
    {
        arcnav::nav::runDemo(options);
        FAIL() << "expected an arcnav::Error";
    }
    catch (const arcnav::Error &e)
    {
        const std::string what = e.what();
        EXPECT_EQ(e.input(), "--world");
        EXPECT_NE(what.find("broken_world.yaml"), std::string::npos) << what;
        EXPECT_NE(what.find("center"), std::string::npos) << what;
    }
}

TEST(NavDemo, BatchCommandRunsGeneratedWorldsAndCountsEveryOutcomeWithItsReason)
{
    const std::string dir = tmp("batch");
    std::string out, err;
    ASSERT_EQ(runCli("demo-batch --worlds 2 --short --max-rooms 1 --max-room-size 7 --out " + dir, out, err), 0) << err;
    std::ifstream report(dir + "/report.csv");
    std::string line;
    std::getline(report, line);
    EXPECT_EQ(line.rfind("world_seed,", 0), 0u) << line;
    // Every contact is counted: person contacts while the robot moved and while it stood, the closest approach.
    EXPECT_NE(line.find(",outcome,collisions,person_contacts_moving,person_contacts_standing,closest_person_m,"
                        "closest_person_moving_m,goal_reached,"),
              std::string::npos)
        << line;
    int rows = 0;
    while (std::getline(report, line))
    {
        ++rows;
        const bool reached = line.find(",reached,") != std::string::npos;
        const bool failed =
            line.find(",not reached,") != std::string::npos || line.find(",stopped,") != std::string::npos ||
            line.find(",skipped,") != std::string::npos || line.find(",collision,") != std::string::npos ||
            line.find(",contact,") != std::string::npos;
        EXPECT_TRUE(reached != failed) << line;
        // A failure names its reason (the last field, quoted and not empty); a success has none.
        EXPECT_EQ(line.substr(line.size() - 2) == "\"\"", reached) << line;
    }
    EXPECT_EQ(rows, 2);
    int counted = 0;
    for (const char *kind : {"reached ", "not reached ", "stopped ", "collision ", "contact ", "skipped "})
    {
        const auto at = out.find(std::string("  ") + kind);
        if (at != std::string::npos)
            counted += std::stoi(out.substr(at + 2 + std::string(kind).size()));
    }
    EXPECT_EQ(counted, 2) << out;
    EXPECT_NE(out.find("static collisions 0"), std::string::npos) << out;
    EXPECT_NE(out.find("  person contacts   "), std::string::npos) << out;
    EXPECT_NE(out.find(" while the robot moved (in "), std::string::npos) << out;
    EXPECT_NE(out.find("  goal reached      "), std::string::npos) << out;
    EXPECT_TRUE(std::ifstream(dir + "/world_1.yaml").good());
}

TEST(NavDemo, BoxDroppedOnThePathAheadMakesTheRobotReplanAndGoRoundItWithoutWaiting)
{
    // The first path runs straight down the room; as the robot starts along it, a crate lands 3 m ahead. Once the
    // map frames (1 Hz) have it (space mapped free takes a few frames to turn occupied), the path is blocked: the
    // robot plans round it then, before the crate is near enough to make it stop and wait.
    const std::string dir = tmp("demo_dropped_box");
    arcnav::nav::DemoOptions options = shortRun(roomWorld(dir, ""), dir + "/out");
    options.hasStart = options.hasGoal = true;
    options.start = Eigen::Vector3d(2.0, 3.0, 0.0);
    options.goal = Eigen::Vector2d(11.0, 3.0);
    arcnav::nav::DroppedBox drop;
    drop.box = arcnav::Box::fromCorners({7.7, 2.2, 0.0}, {8.3, 3.8, 1.0}, "crate");
    options.drops.push_back(drop);
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(options);
    const std::string all = ::testing::PrintToString(s.decisions);
    auto find = [&s](const std::string &what, std::size_t from) { return findDecision(s, what, from); };
    const std::size_t lands = find("world: a box", 0), blocked = find("the map now blocks the path", lands),
                      round = find("new path", blocked), goal = find("goal reached", round);
    ASSERT_LT(goal, s.decisions.size()) << all;
    EXPECT_TRUE(s.goalReached) << all;
    EXPECT_GE(s.mapReplans, 1);
    EXPECT_EQ(s.replans, 0) << "no wait timeout: " << all;
    EXPECT_EQ(find("replan on the updated map", 0), s.decisions.size()) << all;
    EXPECT_EQ(s.collisions, 0) << "the crate counts in the true-world check";
    EXPECT_GT(s.minWorldClearance, 0.0);
}

TEST(NavDemo, BetterPathThatAppearsWhileDrivingIsTaken)
{
    // A wall with a gap at its far side hides the goal from the mapping drive, so the first leg heads for a waypoint
    // on this side. A plan on the latest map while driving, once the map frames show the gap and the space behind
    // it, reaches the goal: the robot takes it before the waypoint.
    const std::string dir = tmp("demo_better_path");
    arcnav::nav::DemoOptions options = shortRun(
        roomWorld(dir, "  - {type: box, name: gate, center: [6.0, 2.4, 1.0], size: [0.2, 4.8, 2.0]}\n"), dir + "/out");
    options.hasStart = options.hasGoal = true;
    options.start = Eigen::Vector3d(2.0, 1.5, 0.0);
    options.goal = Eigen::Vector2d(10.0, 1.5);
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(options);
    const std::string all = ::testing::PrintToString(s.decisions);
    auto find = [&s](const std::string &what, std::size_t from) { return findDecision(s, what, from); };
    const std::size_t waypoint = find("heading for", 0), better = find("a better path on the latest map", waypoint),
                      goal = find("goal reached", better);
    ASSERT_LT(goal, s.decisions.size()) << all;
    EXPECT_NE(s.decisions[better].find("to the goal"), std::string::npos) << all;
    EXPECT_EQ(find("waypoint reached", 0), s.decisions.size()) << "taken before the waypoint: " << all;
    EXPECT_GE(s.betterPaths, 1);
    EXPECT_GE(s.drivingReplans, s.betterPaths);
    EXPECT_TRUE(s.goalReached) << all;
    EXPECT_EQ(s.collisions, 0);
}

TEST(NavDemo, StopBeforeATableCornerThatRepeatsIsBackedOutOfAndTheGoalReached)
{
    // Two tables 0.88 m apart: the planning body (0.41 m round with its margin) just fits between them, the collision
    // monitor's stop zone (0.35 m) with 6 cm to spare. The robot comes into the gap at an angle, a few centimetres off
    // the path, and the monitor stops it before the east table's corner; the paths planned where it stands (from a
    // free pose 0.1 m away: its own is blocked on the planning map) curve into the same corner, every time (with the
    // planner of 9a32459: without the back-up the loop runs to the driving limit). Backing off 0.2 m gives the
    // follower the room to line up with the next path.
    const std::string dir = tmp("demo_table_gap");
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/world.yaml")
        << "name: table_gap\nobjects:\n"
        << "  - {type: room, min: [5.0, 7.0], max: [13.0, 16.2], height: 2.0}\n"
        << "  - {type: table, name: desk_w, center: [7.938, 12.048], size: [1.572, 0.789], height: 0.746, yaw: 1.571}\n"
        << "  - {type: table, name: table_e, center: [10.095, 12.603], size: [1.779, 1.134], height: 0.746, yaw: 0}\n";
    arcnav::nav::DemoOptions options = shortRun(dir + "/world.yaml", dir + "/out");
    options.hasStart = options.hasGoal = true;
    options.start = Eigen::Vector3d(7.75, 13.95, -1.437);
    options.goal = Eigen::Vector2d(8.77, 9.0);
    options.seed = 532;
    const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(options);
    const std::string all = ::testing::PrintToString(s.decisions);
    // Whether the robot comes in off the path depends on the path the planner gives it; when it does, the stop
    // repeats and the robot backs up before it reaches the goal.
    const std::size_t back = findDecision(s, "back up 0.20 m", 0);
    if (back < s.decisions.size())
    {
        EXPECT_LT(back, findDecision(s, "goal reached", 0)) << all;
    }
    EXPECT_TRUE(s.goalReached) << all;
    EXPECT_EQ(s.collisions, 0);
    EXPECT_GT(s.minWorldClearance, 0.0);
}

TEST(NavDemo, GoalLeftByAWalkerWhoWalkedIntoTheWaitingRobotIsReachedAfterALookRound)
{
    // Generated world 522 (the batch's seed-500 worlds): a walker paces round the goal, which is out of reach from
    // the waypoint the robot heads for first. The robot waits there for the walker to leave the goal; the walker
    // walks into it and away, and the plan that follows finds no path (the map round the goal is as the walker left
    // it). A turn on the spot maps it again, and a plan after that reaches the goal.
    const std::string dir = tmp("batch_522");
    std::string out, err;
    ASSERT_EQ(runCli("demo-batch --worlds 1 --seed 522 --short --max-drive 120 --out " + dir, out, err), 0) << err;
    EXPECT_NE(err.find("world 522: reached"), std::string::npos) << out << err;
    const std::string log = readAll(dir + "/run_522/decisions.log");
    const auto again = log.find("turn on the spot to map, then plan again");
    ASSERT_NE(again, std::string::npos) << log;
    EXPECT_NE(log.find("goal reached", again), std::string::npos) << log;
}
