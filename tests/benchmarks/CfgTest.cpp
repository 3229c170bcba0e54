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

// Tests of the OMPL.app-style .cfg problems: the INI reader, the shipped configurations, the meshes, the FCL
// collision checker at known poses, the motion validator, planning on the problem, and malformed configurations.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/samplers/ObstacleBasedValidStateSampler.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "arcnav/benchmark/Config.h"
#include "arcnav/benchmark/MeshProblem.h"
#include "arcnav/benchmark/OmplAppConfig.h"
#include "arcnav/benchmark/ProblemFactory.h"
#include "arcnav/benchmark/Runner.h"

namespace ab = arcnav::benchmark;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    const std::string kSource = ARCNAV_SOURCE_DIR;
    const std::string kMeshes = kSource + "/benchmarks/problems/meshes";
    const std::string kCfg = kSource + "/benchmarks/problems/sets/cfg/wall_window.cfg";

    // A mesh of kMeshes read as the mesh problems read it.
    arcnav::TriangleMesh meshFile(const std::string &name)
    {
        return arcnav::loadTriangleMesh(kMeshes + "/" + name, arcnav::MeshImport::OmplApp);
    }

    // A valid configuration whose mesh paths are relative to kMeshes.
    const char *kGood = R"([problem]
name=unit_box
robot=robot_box.stl
world=wall_window.obj
start.x=-2
start.y=-1.5
start.z=0
start.theta=1.5707963267948966
start.axis.x=0
start.axis.y=0
start.axis.z=1
goal.x=2
goal.y=1.5
goal.z=0.5
goal.theta=0
goal.axis.x=0
goal.axis.y=0
goal.axis.z=1
volume.min.x=-3
volume.min.y=-3
volume.min.z=-3
volume.max.x=3
volume.max.y=3
volume.max.z=3

[benchmark]
time_limit=2.5
mem_limit=1000
run_count=7

[planner]
rrtconnect=
rrtconnect.range=0.5
bitstar2=
)";

    std::string replaced(std::string text, const std::string &from, const std::string &to)
    {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at == std::string::npos)
            return text;
        return text.replace(at, from.size(), to);
    }

    std::string errorOf(const std::string &text)
    {
        try
        {
            ab::parseOmplAppConfig(text, "unit.cfg", kMeshes);
        }
        catch (const arcnav::Error &e)
        {
            return e.what();
        }
        return "";
    }

    arcnav::problems::Problem wallProblem()
    {
        return ab::makeProblem(ab::loadProblemSet(kCfg).problems.at(0));
    }

    // The shipped wall_window.cfg with `collision_checking=conservative`.
    arcnav::problems::Problem conservativeWallProblem()
    {
        std::ifstream in(kCfg);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const ab::ProblemSet set =
            ab::parseOmplAppConfig(replaced(text, "[problem]\n", "[problem]\ncollision_checking=conservative\n"),
                                   "wall_window.cfg", kSource + "/benchmarks/problems/sets/cfg");
        return ab::makeProblem(set.problems.at(0));
    }

    // An SE(3) state at (x, y, z) rotated by `angle` about the axis (ax, ay, az).
    ob::ScopedState<ob::SE3StateSpace> pose(const ob::StateSpacePtr &space, double x, double y, double z,
                                            double angle = 0.0, double ax = 0.0, double ay = 0.0, double az = 1.0)
    {
        ob::ScopedState<ob::SE3StateSpace> s(space);
        s->setXYZ(x, y, z);
        s->rotation().setAxisAngle(ax, ay, az, angle);
        return s;
    }
} // namespace

TEST(CfgIni, KeepsOrderRepeatsLinesAndComments)
{
    const auto entries =
        ab::parseIni("# comment\n[a]\nk = v # trailing\n; semicolon comment\n\n[b]\nx=\nx=2\n", "f.cfg");
    ASSERT_EQ(entries.size(), 3u);
    EXPECT_EQ(entries[0].section, "a");
    EXPECT_EQ(entries[0].key, "k");
    EXPECT_EQ(entries[0].value, "v");
    EXPECT_EQ(entries[0].line, 3);
    EXPECT_EQ(entries[1].section, "b");
    EXPECT_EQ(entries[1].value, "");
    EXPECT_EQ(entries[2].value, "2");
    EXPECT_EQ(entries[2].line, 8);
}

TEST(CfgIni, RejectsLinesThatAreNotKeyValue)
{
    EXPECT_THROW(ab::parseIni("[a]\nk=v\njust words\n", "f.cfg"), arcnav::Error);
    try
    {
        ab::parseIni("k=v\n", "f.cfg");
        FAIL() << "no error for a key before any section";
    }
    catch (const arcnav::Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("f.cfg:1: key 'k' before any section"), std::string::npos) << e.what();
    }
}

TEST(CfgConfig, ShippedConfigLoads)
{
    const ab::ProblemSet set = ab::loadProblemSet(kCfg);
    EXPECT_EQ(set.name, "wall_window_box");
    EXPECT_DOUBLE_EQ(set.timeLimit, 5.0);
    EXPECT_DOUBLE_EQ(set.memoryLimit, 4096.0);
    EXPECT_EQ(set.runs, 50u);
    EXPECT_EQ(set.savePaths, "shortest");
    EXPECT_EQ(set.defaultOutDir, kSource + "/benchmarks/problems/sets/cfg");
    const std::vector<std::string> planners{"RRTConnect",      "BITstar",        "AITstar",
                                            "InformedRRTstar", "BITstar2-mixed", "BITstar2-adaptive"};
    EXPECT_EQ(set.planners, planners);
    EXPECT_TRUE(set.plannerTypes.empty());
    EXPECT_EQ(set.plannerParameters.at("BITstar2-adaptive").at("connection_strategy"), "adaptive");
    ASSERT_EQ(set.problems.size(), 1u);
    const ab::ProblemSpec &p = set.problems[0];
    EXPECT_EQ(p.kind, "se3_mesh");
    EXPECT_EQ(p.name, "wall_window_box");
    EXPECT_DOUBLE_EQ(p.timeLimit, 5.0);
    EXPECT_EQ(p.mesh.robotMesh, kSource + "/benchmarks/problems/sets/cfg/../../meshes/robot_box.stl");
    EXPECT_TRUE(p.mesh.hasVolume);
    EXPECT_DOUBLE_EQ(p.mesh.volumeMin[1], -3.0);
    EXPECT_DOUBLE_EQ(p.mesh.goalPosition[2], 0.5);
    EXPECT_DOUBLE_EQ(p.mesh.startAxisAngle[2], 1.0);
    EXPECT_NEAR(p.mesh.startAxisAngle[3], M_PI / 2.0, 1e-12);
    EXPECT_TRUE(std::isnan(p.mesh.objectiveThreshold));

    const ab::ProblemSet l = ab::loadProblemSet(kSource + "/benchmarks/problems/sets/cfg/l_window.cfg");
    EXPECT_EQ(l.name, "wall_window_l");
    EXPECT_NO_THROW(ab::makeProblem(l.problems.at(0)));
}

TEST(CfgConfig, RepeatedAndRenamedPlanners)
{
    std::string text = replaced(kGood, "bitstar2=\n",
                                "bitstar2=\nrrtconnect=\nbitstar2=\nbitstar2.name=mine\nbitstar2.samples_per_batch=50\n"
                                "bitstar2=\nbitstar2.connection_strategy=nearest\n");
    const ab::ProblemSet set = ab::parseOmplAppConfig(text, "unit.cfg", kMeshes);
    const std::vector<std::string> planners{"RRTConnect", "BITstar2-mixed", "RRTConnect-2", "mine", "BITstar2-nearest"};
    EXPECT_EQ(set.planners, planners);
    EXPECT_EQ(set.plannerTypes.at("RRTConnect-2"), "RRTConnect");
    EXPECT_EQ(set.plannerTypes.at("mine"), "BITstar2-mixed");
    EXPECT_EQ(set.plannerTypes.at("BITstar2-nearest"), "BITstar2-mixed");
    EXPECT_EQ(set.plannerParameters.at("RRTConnect").at("range"), "0.5");
    EXPECT_EQ(set.plannerParameters.count("RRTConnect-2"), 0u); // parameters belong to the latest instance only
    EXPECT_EQ(set.plannerParameters.at("mine").at("samples_per_batch"), "50");
    EXPECT_EQ(set.defaultOutDir, kMeshes); // no `output`: the .cfg's folder
    const ab::ProblemSet out =
        ab::parseOmplAppConfig(replaced(kGood, "run_count=7\n", "run_count=7\noutput=logs\n"), "unit.cfg", kMeshes);
    EXPECT_EQ(out.defaultOutDir, kMeshes + "/logs");
    EXPECT_EQ(out.runs, 7u);
}

TEST(CfgMeshes, LoadWithTheExpectedGeometry)
{
    const arcnav::TriangleMesh box = meshFile("robot_box.stl");
    EXPECT_EQ(box.triangles.size(), 12u);
    // assimp reads single precision.
    EXPECT_LT((box.lower() - fcl::Vector3d(-0.6, -0.2, -0.2)).norm(), 1e-6);
    EXPECT_LT((box.upper() - fcl::Vector3d(0.6, 0.2, 0.2)).norm(), 1e-6);
    const arcnav::TriangleMesh wall = meshFile("wall_window.obj");
    EXPECT_EQ(wall.triangles.size(), 48u);
    EXPECT_LT((wall.lower() - fcl::Vector3d(-0.1, -4.0, -4.0)).norm(), 1e-6);
    const arcnav::TriangleMesh lMesh = meshFile("robot_l.stl");
    const ab::RobotGeometry l = ab::makeRobotGeometry(lMesh);
    EXPECT_NEAR(l.thinnestExtent, 0.3, 1e-6);
    // Moved to the mean of its vertices (OMPL.app's origin), about the mean of its two boxes' centres (0.325, 0.3,
    // 0.15): not the bounding box's centre (0.5, 0.3, 0.15).
    const fcl::Vector3d origin = ab::robotOrigin(lMesh, false);
    EXPECT_GT(origin.x(), 0.3);
    EXPECT_LT(origin.x(), 0.4);
    EXPECT_NEAR(origin.y(), 0.3, 0.02);
    EXPECT_NEAR(origin.z(), 0.15, 1e-6);
    EXPECT_LT((l.mesh.lower() - (fcl::Vector3d(0.0, 0.0, 0.0) - origin)).norm(), 1e-6);
    EXPECT_LT((l.mesh.upper() - (fcl::Vector3d(1.0, 0.6, 0.3) - origin)).norm(), 1e-6);
    EXPECT_NEAR(ab::robotOrigin(lMesh, true).z(), 0.0, 1e-12); // planar problems keep the mesh's heights
    const ab::RobotGeometry b = ab::makeRobotGeometry(box);
    EXPECT_NEAR(ab::motionCheckDisplacement(b), 0.1, 1e-6);
    EXPECT_NEAR(ab::motionCheckStep(b), 0.1 / (2.0 * std::sqrt(0.36 + 0.04 + 0.04)), 1e-6);
    EXPECT_NEAR(ab::collisionMargin(b), 0.051, 1e-6);
}

TEST(CfgProblem, SpaceBoundsAndMotionResolution)
{
    const auto p = wallProblem();
    EXPECT_EQ(p.space()->getDimension(), 6u);
    const auto &bounds = p.space()->as<ob::SE3StateSpace>()->getBounds();
    EXPECT_DOUBLE_EQ(bounds.low[0], -3.0);
    EXPECT_DOUBLE_EQ(bounds.high[2], 3.0);
    // OMPL.app's semantics by default: the space's own resolution (OMPL's default, 1 % of the maximum extent).
    EXPECT_DOUBLE_EQ(p.si()->getStateValidityCheckingResolution(), 0.01);
    EXPECT_TRUE(p.si()->isValid(p.pdef()->getStartState(0)));
    // Conservative checking: the step tied to the robot's size.
    const auto c = conservativeWallProblem();
    const double step = ab::motionCheckStep(ab::makeRobotGeometry(meshFile("robot_box.stl")));
    EXPECT_NEAR(c.si()->getStateValidityCheckingResolution() * c.space()->getMaximumExtent(), step, 1e-9);
}

TEST(CfgProblem, OptionalVolumeThresholdAndSampler)
{
    std::string text = kGood;
    for (const char *key : {"volume.min.x=-3\n", "volume.min.y=-3\n", "volume.min.z=-3\n", "volume.max.x=3\n",
                            "volume.max.y=3\n", "volume.max.z=3\n"})
        text = replaced(text, key, "");
    text = replaced(text, "goal.axis.z=1\n",
                    "goal.axis.z=1\nobjective=length\nobjective.threshold=7.5\n"
                    "sampler=obstacle_based\n");
    const ab::ProblemSet set = ab::parseOmplAppConfig(text, "unit.cfg", kMeshes);
    EXPECT_FALSE(set.problems.at(0).mesh.hasVolume);
    const auto p = ab::makeProblem(set.problems.at(0));
    // Without a volume: the bounding box of the world (x in [-0.1, 0.1], y and z in [-4, 4]) and of start and goal.
    const auto &bounds = p.space()->as<ob::SE3StateSpace>()->getBounds();
    EXPECT_NEAR(bounds.low[0], -2.0, 1e-6);
    EXPECT_NEAR(bounds.high[0], 2.0, 1e-6);
    EXPECT_NEAR(bounds.low[1], -4.0, 1e-6);
    EXPECT_NEAR(bounds.high[2], 4.0, 1e-6);
    EXPECT_DOUBLE_EQ(p.pdef()->getOptimizationObjective()->getCostThreshold().value(), 7.5);
    EXPECT_NE(dynamic_cast<ob::ObstacleBasedValidStateSampler *>(p.si()->allocValidStateSampler().get()), nullptr);
}

TEST(CfgProblem, CollisionCheckerAtKnownPoses)
{
    const auto p = conservativeWallProblem();
    const auto &space = p.space();
    const auto *checker = dynamic_cast<const ab::MeshCollisionChecker *>(p.si()->getStateValidityChecker().get());
    ASSERT_NE(checker, nullptr);
    EXPECT_NEAR(checker->margin(), 0.051, 1e-6);
    // valid: the planner's answer (bounds, no contact, clearance >= margin); touches: the true geometry.
    const auto valid = [&p](const ob::ScopedState<ob::SE3StateSpace> &s) { return p.si()->isValid(s.get()); };
    const auto touches = [checker](const ob::ScopedState<ob::SE3StateSpace> &s)
    { return checker->collides(ab::poseOf(s.get())); };
    // Far from the wall, any orientation.
    EXPECT_TRUE(valid(pose(space, -2.0, -2.0, -2.0)));
    EXPECT_TRUE(valid(pose(space, 2.0, 2.0, 2.0, 1.0, 1.0, 1.0, 0.0)));
    EXPECT_FALSE(touches(pose(space, -2.0, -2.0, -2.0)));
    // Straddling the wall away from the window.
    EXPECT_TRUE(touches(pose(space, 0.0, -2.0, -2.0)));
    EXPECT_FALSE(valid(pose(space, 0.0, -2.0, -2.0)));
    EXPECT_TRUE(touches(pose(space, 0.0, -2.0, -2.0, M_PI / 2.0, 0.0, 0.0, 1.0)));
    // Near the wall's face (x = 0.1); the box reaches 0.6 along x from its centre.
    EXPECT_TRUE(touches(pose(space, 0.65, -2.0, 0.0)));  // 0.05 into the wall
    EXPECT_FALSE(touches(pose(space, 0.74, -2.0, 0.0))); // 0.04 short of it: no contact, but within the margin
    EXPECT_FALSE(valid(pose(space, 0.74, -2.0, 0.0)));
    EXPECT_NEAR(checker->clearance(pose(space, 0.74, -2.0, 0.0).get()), 0.04, 1e-4);
    EXPECT_TRUE(valid(pose(space, 0.8, -2.0, 0.0))); // 0.1 short of it
    // In the window (y in [0, 1.2], z in [-0.6, 0.6]): along x it fits; turned 75 degrees towards y or z it does not
    // (the corner at 0.6 along and -0.2 across the box is at x = -0.04, inside the wall, and 0.63 > 0.6 off centre).
    EXPECT_TRUE(valid(pose(space, 0.0, 0.6, 0.0)));
    EXPECT_TRUE(valid(pose(space, 0.0, 0.6, 0.0, M_PI / 2.0, 1.0, 0.0, 0.0))); // rolled: same cross-section
    EXPECT_TRUE(touches(pose(space, 0.0, 0.6, 0.0, 75.0 * M_PI / 180.0, 0.0, 0.0, 1.0)));
    EXPECT_TRUE(touches(pose(space, 0.0, 0.6, 0.0, -75.0 * M_PI / 180.0, 0.0, 1.0, 0.0)));
    EXPECT_FALSE(touches(pose(space, 0.0, 0.6, 0.0, 30.0 * M_PI / 180.0, 0.0, 0.0, 1.0))); // a smaller turn fits
    EXPECT_FALSE(touches(pose(space, 0.0, 0.6, 0.35))); // top at 0.55: 0.05 below the window's top
    EXPECT_FALSE(valid(pose(space, 0.0, 0.6, 0.35)));   // ... which is within the margin
    EXPECT_TRUE(valid(pose(space, 0.0, 0.6, 0.3)));
    EXPECT_TRUE(touches(pose(space, 0.0, 0.6, 0.45))); // top at 0.65: through the window's top
    // Outside the volume.
    EXPECT_FALSE(valid(pose(space, 3.5, -2.0, -2.0)));
}

TEST(CfgProblem, MotionValidatorSeesTheWall)
{
    const auto p = conservativeWallProblem();
    const auto &space = p.space();
    auto motion = [&p](const ob::ScopedState<ob::SE3StateSpace> &a, const ob::ScopedState<ob::SE3StateSpace> &b)
    { return p.si()->checkMotion(a.get(), b.get()); };
    EXPECT_FALSE(motion(pose(space, -2.0, -2.0, -2.0), pose(space, 2.0, -2.0, -2.0)));
    EXPECT_TRUE(motion(pose(space, -2.0, 0.6, 0.0), pose(space, 2.0, 0.6, 0.0)));
    EXPECT_FALSE(motion(pose(space, -2.0, 0.6, 0.0, M_PI / 2.0), pose(space, 2.0, 0.6, 0.0, M_PI / 2.0)));
    // Turning on the spot 0.45 from the wall's middle, away from the window: across y (x in [-0.65, -0.25]) and at
    // -85 degrees (x up to -0.2) the box is clear of the wall (x >= -0.1), but the shortest turn between them
    // passes along x, where it reaches x = 0.15.
    const double deg = M_PI / 180.0;
    EXPECT_TRUE(p.si()->isValid(pose(space, -0.45, -2.0, 0.0, 90.0 * deg).get()));
    EXPECT_TRUE(p.si()->isValid(pose(space, -0.45, -2.0, 0.0, -85.0 * deg).get()));
    EXPECT_FALSE(motion(pose(space, -0.45, -2.0, 0.0, 90.0 * deg), pose(space, -0.45, -2.0, 0.0, -85.0 * deg)));
    // Sliding sideways along the wall, across the window's y range: clear.
    EXPECT_TRUE(motion(pose(space, -0.45, -2.0, 0.0, 90.0 * deg), pose(space, -0.45, 2.0, 0.0, 90.0 * deg)));
}

TEST(CfgProblem, RRTConnectFindsAPathTheCheckerConfirmsFinely)
{
    // The unit problem with the box already along x at the start and goal: it still has to find the window.
    const ab::ProblemSet set =
        ab::parseOmplAppConfig(replaced(replaced(kGood, "start.theta=1.5707963267948966", "start.theta=0"),
                                        "[problem]\n", "[problem]\ncollision_checking=conservative\n"),
                               "unit.cfg", kMeshes);
    auto p = ab::makeProblem(set.problems.at(0));
    auto planner = std::make_shared<og::RRTConnect>(p.si());
    planner->setRange(1.0);
    p.setup->setPlanner(planner);
    // RRTConnect stops at its first solution. This test is about the path, not the planner: its rare long runs in
    // the window's narrow passage (on a loaded machine) get fresh attempts rather than failing the test.
    ob::PlannerStatus status;
    for (int attempt = 0; attempt < 3 && status != ob::PlannerStatus::EXACT_SOLUTION; ++attempt)
    {
        p.setup->clear();
        status = p.setup->solve(60.0);
    }
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    og::PathGeometric path = p.setup->getSolutionPath();
    const auto *checker = dynamic_cast<const ab::MeshCollisionChecker *>(p.si()->getStateValidityChecker().get());
    ASSERT_NE(checker, nullptr);
    // Re-check at a quarter of the planner's step with the true geometry (no margin): no contact anywhere, which
    // the margin guarantees; the path crosses x = 0 through the window.
    const double step = 0.25 * p.si()->getStateValidityCheckingResolution() * p.space()->getMaximumExtent();
    ob::State *s = p.si()->allocState();
    bool crossed = false;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const double d = p.si()->distance(path.getState(i), path.getState(i + 1));
        const unsigned int n = std::max(1u, static_cast<unsigned int>(std::ceil(d / step)));
        for (unsigned int k = 0; k <= n; ++k)
        {
            p.space()->interpolate(path.getState(i), path.getState(i + 1), static_cast<double>(k) / n, s);
            ASSERT_TRUE(p.si()->satisfiesBounds(s));
            ASSERT_FALSE(checker->collides(ab::poseOf(s))) << "segment " << i << " at " << k << "/" << n;
            const auto *se3 = s->as<ob::SE3StateSpace::StateType>();
            if (std::fabs(se3->getX()) < 0.05)
            {
                crossed = true;
                EXPECT_GT(se3->getY(), 0.0);
                EXPECT_LT(se3->getY(), 1.2);
                EXPECT_GT(se3->getZ(), -0.6);
                EXPECT_LT(se3->getZ(), 0.6);
            }
        }
    }
    p.si()->freeState(s);
    EXPECT_TRUE(crossed);
}

TEST(CfgErrors, MissingProblemKeys)
{
    std::string e = errorOf(replaced(kGood, "start.z=0\n", ""));
    EXPECT_NE(e.find("unit.cfg: [problem] start.z: missing key; expected a number (the start position's z"),
              std::string::npos)
        << e;
    e = errorOf(replaced(kGood, "name=unit_box\n", ""));
    EXPECT_NE(e.find("unit.cfg: [problem] name: missing key; expected an identifying name"), std::string::npos) << e;
    e = errorOf(replaced(kGood, "goal.axis.y=0\n", ""));
    EXPECT_NE(e.find("[problem] goal.axis.y: missing key; expected a number"), std::string::npos) << e;
    e = errorOf(replaced(kGood, "volume.max.z=3\n", ""));
    EXPECT_NE(e.find("[problem] volume.max.z: missing key; expected a number (all six"), std::string::npos) << e;
    e = errorOf(replaced(kGood, "robot=robot_box.stl\n", ""));
    EXPECT_NE(e.find("[problem] robot: missing key; expected the path of a mesh file"), std::string::npos) << e;
    e = errorOf(replaced(kGood, "time_limit=2.5\n", ""));
    EXPECT_NE(e.find("unit.cfg: [benchmark] time_limit: missing key; expected a positive number of seconds"),
              std::string::npos)
        << e;
}

TEST(CfgErrors, BadValuesAndUnknownKeys)
{
    std::string e = errorOf(replaced(kGood, "start.x=-2\n", "start.x=left\n"));
    EXPECT_NE(e.find("unit.cfg:5: [problem] start.x: expected a number"), std::string::npos) << e;
    EXPECT_NE(e.find("got 'left'"), std::string::npos) << e;
    e = errorOf(replaced(kGood, "run_count=7\n", "run_count=2.5\n"));
    EXPECT_NE(e.find("[benchmark] run_count: expected a positive integer, got '2.5'"), std::string::npos) << e;
    e = errorOf(replaced(kGood, "mem_limit=1000\n", "mem_limit=1000\ntime_limt=3\n"));
    EXPECT_NE(e.find("unit.cfg:29: [benchmark] time_limt: unknown key; expected one of: time_limit"), std::string::npos)
        << e;
    e = errorOf(replaced(kGood, "volume.max.z=3\n", "volume.max.z=3\nobjective=energy\n"));
    EXPECT_NE(e.find("unit.cfg:25: [problem] objective: unknown objective 'energy'; expected length, "
                     "max_min_clearance or mechanical_work"),
              std::string::npos)
        << e;
    e = errorOf(replaced(kGood, "volume.max.x=3\n", "volume.max.x=-4\n"));
    EXPECT_NE(e.find("[problem] volume.max.x: expected a number above volume.min.x = -3, got '-4'"), std::string::npos)
        << e;
    e = errorOf(std::string(kGood) + "[solver]\nx=1\n");
    EXPECT_NE(e.find("[solver]: unknown section; expected [problem], [benchmark] or [planner]"), std::string::npos)
        << e;
    e = errorOf(replaced(kGood, "run_count=7\n", "run_count=7\nrun_count=8\n"));
    EXPECT_NE(e.find("[benchmark] run_count: given twice (first on line 29)"), std::string::npos) << e;
}

TEST(CfgErrors, Planners)
{
    std::string e;
    {
        // Parameters are checked when the planner is made (as --check and the run do), with the key's line.
        const ab::ProblemSet set = ab::parseOmplAppConfig(
            replaced(kGood, "rrtconnect.range=0.5\n", "rrtconnect.rang=0.5\n"), "unit.cfg", kMeshes);
        const auto problem = ab::makeProblem(set.problems.at(0));
        EXPECT_NO_THROW(ab::makeSetPlanner(set, "BITstar2-mixed", problem.si()));
        try
        {
            ab::makeSetPlanner(set, "RRTConnect", problem.si());
            e = "";
        }
        catch (const arcnav::Error &err)
        {
            e = err.what();
        }
        const ab::ProblemSet good = ab::parseOmplAppConfig(kGood, "unit.cfg", kMeshes);
        const auto planner = ab::makeSetPlanner(good, "RRTConnect", problem.si());
        EXPECT_EQ(planner->params().getParam("range")->getValue(), "0.5");
    }
    EXPECT_NE(e.find("unit.cfg:33: [planner] rrtconnect.rang: planner 'RRTConnect' has no parameter 'rang'; "
                     "expected one of:"),
              std::string::npos)
        << e;
    e = errorOf(replaced(kGood, "rrtconnect=\nrrtconnect.range=0.5\nbitstar2=\n", ""));
    EXPECT_NE(e.find("unit.cfg: [planner]: no planners; expected at least one planner key"), std::string::npos) << e;
    e = errorOf(replaced(kGood, "bitstar2=\n", "bitstar2=\nbitstar2=\nbitstar2.name=RRTConnect\n"));
    EXPECT_NE(e.find("planner name 'RRTConnect' is used twice"), std::string::npos) << e;
    e = errorOf(replaced(kGood, "bitstar2=\n", "bitstar2=\nbitstar2.name=\n"));
    EXPECT_NE(e.find("unit.cfg:35: [planner] bitstar2.name: empty name; expected the planner instance's name"),
              std::string::npos)
        << e;
}

TEST(CfgErrors, BadAndUnreadableMeshes)
{
    std::string e = errorOf(replaced(kGood, "world=wall_window.obj", "world=nowhere/wall.obj"));
    EXPECT_NE(e.find("unit.cfg:4: [problem] world: cannot read '" + kMeshes +
                     "/nowhere/wall.obj'; expected the path of a mesh file"),
              std::string::npos)
        << e;
    // A file that exists but is no mesh: the set parses, building the problem names the key and assimp's reason.
    const std::string junk = testing::TempDir() + "/junk_robot.stl";
    std::ofstream(junk) << "this is not a mesh\n";
    const ab::ProblemSet set =
        ab::parseOmplAppConfig(replaced(kGood, "robot=robot_box.stl", "robot=" + junk), "unit.cfg", kMeshes);
    try
    {
        ab::makeProblem(set.problems.at(0));
        FAIL() << "no error for an unreadable mesh";
    }
    catch (const arcnav::Error &err)
    {
        e = err.what();
    }
    EXPECT_NE(e.find("unit.cfg:3: [problem] robot: cannot use the robot mesh '" + junk + "': assimp cannot read it"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("expected a readable mesh file with triangles"), std::string::npos) << e;
    std::remove(junk.c_str());
}

TEST(CfgErrors, StartInCollision)
{
    const ab::ProblemSet set =
        ab::parseOmplAppConfig(replaced(kGood, "start.x=-2\n", "start.x=0\n"), "unit.cfg", kMeshes);
    try
    {
        ab::makeProblem(set.problems.at(0));
        FAIL() << "no error for a start in collision";
    }
    catch (const arcnav::Error &err)
    {
        EXPECT_NE(std::string(err.what()).find("problem 'unit_box' (kind se3_mesh): the start pose"), std::string::npos)
            << err.what();
        EXPECT_NE(std::string(err.what()).find("is in collision"), std::string::npos) << err.what();
    }
}
