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

// OMPL.app compatibility of the .cfg reader and its problems: [planner] sections as OMPL.app's own configurations
// write them (repeated keys, names with '*', parameters before the key, unknown keys, per-planner problem.* keys),
// the robot's origin at the mean of its vertices, the three collision-checking semantics on known contact cases,
// 2D (SE(2)) configurations, the objectives, and malformed configurations of each new kind.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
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
    using Box = std::pair<std::array<double, 3>, std::array<double, 3>>;

    // Writes axis-aligned boxes (12 triangles each, no vertex shared between boxes) as an OBJ file in the test's
    // temporary folder and returns its path.
    /** A temporary file of this process: ctest runs each test case as a process of its own, in parallel, and a
        shared name would let one case overwrite the mesh another is reading. */
    std::string tmpPath(const std::string &name)
    {
        return testing::TempDir() + "/arcnav_cfg_" + std::to_string(getpid()) + "_" + name;
    }

    std::string writeBoxes(const std::string &name, const std::vector<Box> &boxes)
    {
        const std::string path = tmpPath(name);
        std::ofstream out(path);
        int base = 1;
        for (const auto &[lo, hi] : boxes)
        {
            for (int i = 0; i < 8; ++i)
                out << "v " << ((i & 1) ? hi[0] : lo[0]) << " " << ((i & 2) ? hi[1] : lo[1]) << " "
                    << ((i & 4) ? hi[2] : lo[2]) << "\n";
            const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
            for (const auto &q : quads)
            {
                out << "f " << base + q[0] << " " << base + q[1] << " " << base + q[2] << "\n";
                out << "f " << base + q[0] << " " << base + q[2] << " " << base + q[3] << "\n";
            }
            base += 8;
        }
        return path;
    }

    std::string replaced(std::string text, const std::string &from, const std::string &to)
    {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return at == std::string::npos ? text : text.replace(at, from.size(), to);
    }

    // A 3D problem: a 0.2 x 0.2 x 0.2 cube robot and a thin wall (0.02 thick) across x = 0.3 with no opening.
    std::string thinWallConfig()
    {
        const std::string robot = writeBoxes("cube_robot.obj", {{{-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1}}});
        const std::string world = writeBoxes("thin_wall.obj", {{{0.29, -2.0, -2.0}, {0.31, 2.0, 2.0}}});
        return "[problem]\nname=thin_wall\nrobot=" + robot + "\nworld=" + world +
               "\nstart.x=-1.5\nstart.y=0\nstart.z=0\nstart.theta=0\nstart.axis.x=0\nstart.axis.y=0\nstart.axis.z=1\n"
               "goal.x=1.5\ngoal.y=0\ngoal.z=0\ngoal.theta=0\ngoal.axis.x=0\ngoal.axis.y=0\ngoal.axis.z=1\n"
               "volume.min.x=-2\nvolume.min.y=-2\nvolume.min.z=-2\nvolume.max.x=2\nvolume.max.y=2\nvolume.max.z=2\n"
               "[benchmark]\ntime_limit=1\nmem_limit=1000\nrun_count=1\n[planner]\nrrtconnect=\n";
    }

    ab::ProblemSet parse(const std::string &text)
    {
        return ab::parseOmplAppConfig(text, "unit.cfg", testing::TempDir());
    }

    std::string errorOf(const std::string &text, bool build = false)
    {
        try
        {
            const ab::ProblemSet set = parse(text);
            if (build)
                ab::makeProblem(set.problems.at(0));
        }
        catch (const std::exception &e)
        {
            return e.what();
        }
        return "";
    }

    ob::ScopedState<> se3(const arcnav::problems::Problem &p, double x, double y, double z)
    {
        ob::ScopedState<> s(p.space());
        s->as<ob::SE3StateSpace::StateType>()->setXYZ(x, y, z);
        s->as<ob::SE3StateSpace::StateType>()->rotation().setIdentity();
        return s;
    }

    ob::ScopedState<> se2(const arcnav::problems::Problem &p, double x, double y, double yaw)
    {
        ob::ScopedState<> s(p.space());
        s->as<ob::SE2StateSpace::StateType>()->setXY(x, y);
        s->as<ob::SE2StateSpace::StateType>()->setYaw(yaw);
        return s;
    }

    bool contains(const std::vector<std::string> &lines, const std::string &part)
    {
        for (const auto &l : lines)
            if (l.find(part) != std::string::npos)
                return true;
        return false;
    }
} // namespace

// The [planner] section of OMPL.app's resources/3D/cubicles_opt.cfg (names with '*', repeated keys with their own
// names and parameters, `aps`), and the rules of its benchmark/example_complex.cfg (a parameter before its key starts
// an instance; problem.* keys belong to the latest instance), plus a key no planner has.
TEST(CfgOmplApp, PlannerSectionAsOmplAppWritesIt)
{
    std::string text = replaced(thinWallConfig(), "[planner]\nrrtconnect=\n",
                                "[planner]\nprm=\nprmstar=\nprmstar.name=PRM*\nrrtstar=\nrrtstar.name=RRT*\nlbtrrt=\n"
                                "spars2=\nspars2.name=SPARS2\nspars2.stretch_factor=1.2\naps=\naps.name=APS1\n"
                                "aps.num_planners=1\naps=\naps.name=APS4\naps.num_planners=4\nrrtstar=\n"
                                "rrtstar.name=RRT*prune\nrrtstar.tree_pruning=1\n"
                                "rrtconnect.range=50\nrrtconnect=\nrrtconnect.range=100\nrrtconnect=\n"
                                "rrtconnect.range=200\nkpiece=\nproblem.longest_valid_segment_fraction=0.2\n"
                                "kpiece=\nproblem.sampler=gaussian\nfancyplanner=\nfancyplanner.speed=11\n");
    const ab::ProblemSet set = parse(text);
    const std::vector<std::string> planners{"PRM",          "PRM*",    "RRT*",      "LBTRRT",     "SPARS2",
                                            "APS1",         "APS4",    "RRT*prune", "RRTConnect", "RRTConnect-2",
                                            "RRTConnect-3", "KPIECE1", "KPIECE1-2"};
    EXPECT_EQ(set.planners, planners);
    EXPECT_EQ(set.plannerTypes.at("PRM*"), "PRMstar");
    EXPECT_EQ(set.plannerTypes.at("RRT*prune"), "RRTstar");
    EXPECT_EQ(set.plannerTypes.at("APS4"), "AnytimePathShortening");
    EXPECT_EQ(set.plannerParameters.at("RRT*prune").at("tree_pruning"), "1");
    EXPECT_EQ(set.plannerParameters.count("RRT*"), 0u);
    EXPECT_EQ(set.plannerParameters.at("APS1").at("num_planners"), "1");
    EXPECT_EQ(set.plannerParameters.at("APS4").at("num_planners"), "4");
    EXPECT_EQ(set.plannerParameters.at("RRTConnect").at("range"), "50");
    EXPECT_EQ(set.plannerParameters.at("RRTConnect-2").at("range"), "100");
    EXPECT_EQ(set.plannerParameters.at("RRTConnect-3").at("range"), "200");
    EXPECT_EQ(set.plannerContext.at("KPIECE1").at("longest_valid_segment_fraction"), "0.2");
    EXPECT_EQ(set.plannerContext.at("KPIECE1-2").at("sampler"), "gaussian");
    EXPECT_EQ(set.plannerContext.count("KPIECE1-2") + set.plannerContext.count("RRTConnect-3"), 1u);
    // The unknown key is skipped with a warning naming its lines, not refused.
    ASSERT_EQ(set.warnings.size(), 1u);
    EXPECT_NE(set.warnings[0].find("unit.cfg:57, 58: [planner] fancyplanner: not a planner key"), std::string::npos)
        << set.warnings[0];

    // Every instance is made with its name (the log's) and its parameters.
    const auto problem = ab::makeProblem(set.problems.at(0));
    for (const auto &name : set.planners)
    {
        const auto planner = ab::makeSetPlanner(set, name, problem.si());
        EXPECT_EQ(planner->getName(), name);
    }
    EXPECT_EQ(ab::makeSetPlanner(set, "RRT*prune", problem.si())->params().getParam("tree_pruning")->getValue(), "1");
    EXPECT_EQ(ab::fileNamePart("RRT*prune"), "RRT_prune");
}

// Per-planner problem.* keys apply while that instance runs, and the problem's own settings come back for the next.
TEST(CfgOmplApp, PerPlannerProblemKeysApplyToTheirInstanceOnly)
{
    const std::string text =
        replaced(replaced(thinWallConfig(), "[benchmark]", "longest_valid_segment_fraction=0.05\n[benchmark]"),
                 "[planner]\nrrtconnect=\n",
                 "[planner]\nrrtconnect=\nproblem.longest_valid_segment_fraction=0.2\nproblem.sampler=gaussian\n"
                 "problem.standard_deviation=0.3\nproblem.objective.threshold=4.5\nkpiece=\n");
    const ab::ProblemSet set = parse(text);
    const auto problem = ab::makeProblem(set.problems.at(0));
    const auto fraction = [&problem] { return problem.space()->getLongestValidSegmentFraction(); };
    const auto threshold = [&problem]
    { return problem.pdef()->getOptimizationObjective()->getCostThreshold().value(); };
    EXPECT_DOUBLE_EQ(fraction(), 0.05); // the [problem] section's own context key
    const double ownThreshold = threshold();
    ab::configurePlanner(set, "RRTConnect", problem);
    EXPECT_DOUBLE_EQ(fraction(), 0.2);
    EXPECT_DOUBLE_EQ(threshold(), 4.5);
    const auto sampler = problem.si()->allocValidStateSampler();
    ASSERT_NE(dynamic_cast<ob::GaussianValidStateSampler *>(sampler.get()), nullptr);
    EXPECT_DOUBLE_EQ(dynamic_cast<ob::GaussianValidStateSampler *>(sampler.get())->getStdDev(), 0.3);
    ab::configurePlanner(set, "KPIECE1", problem);
    EXPECT_DOUBLE_EQ(fraction(), 0.05);
    EXPECT_DOUBLE_EQ(threshold(), ownThreshold);
    EXPECT_NE(dynamic_cast<ob::UniformValidStateSampler *>(problem.si()->allocValidStateSampler().get()), nullptr);

    // A typo in a per-planner key is a clear error naming its line, when the planner is configured (--check, run).
    const ab::ProblemSet typo =
        parse(replaced(text, "problem.standard_deviation=0.3", "problem.standard_deviaton=0.3"));
    const auto p2 = ab::makeProblem(typo.problems.at(0));
    try
    {
        ab::configurePlanner(typo, "RRTConnect", p2);
        FAIL() << "no error for problem.standard_deviaton";
    }
    catch (const arcnav::Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("unit.cfg:34: [planner] problem.standard_deviaton: unknown key"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("standard_deviation"), std::string::npos) << e.what(); // the sampler's
    }
}

// OMPL.app's robot origin is the mean of the robot's vertices; a start that is free only under that convention loads.
TEST(CfgOmplApp, RobotOriginIsTheMeanOfItsVertices)
{
    // A 2 x 2 x 2 cube with a small cube at x in [2, 2.2]: the vertices' mean is at x = 1.05 (both cubes have as many
    // vertices), the bounding box's centre at x = 0.6.
    const std::string robot =
        writeBoxes("two_cubes.obj", {{{-1.0, -1.0, -1.0}, {1.0, 1.0, 1.0}}, {{2.0, -0.1, -0.1}, {2.2, 0.1, 0.1}}});
    const arcnav::TriangleMesh mesh = arcnav::loadTriangleMesh(robot, arcnav::MeshImport::OmplApp);
    const fcl::Vector3d origin = ab::robotOrigin(mesh, false);
    EXPECT_NEAR(origin.x(), 1.05, 1e-6);
    EXPECT_NEAR(origin.y(), 0.0, 1e-6);
    EXPECT_NEAR(origin.z(), 0.0, 1e-6);
    // At the origin, the robot spans x in [-2.05, 1.15] (vertex mean) rather than [-1.6, 1.6] (box centre): a wall
    // at x in [1.3, 1.5] is clear of it only under OMPL.app's convention.
    const std::string world = writeBoxes("near_wall.obj", {{{1.3, -3.0, -3.0}, {1.5, 3.0, 3.0}}});
    std::string text = replaced(thinWallConfig(), "robot=" + tmpPath("cube_robot.obj"), "robot=" + robot);
    text = replaced(text, "world=" + tmpPath("thin_wall.obj"), "world=" + world);
    text = replaced(text, "start.x=-1.5", "start.x=0");
    text = replaced(text, "goal.x=1.5", "goal.x=-0.5");
    text = replaced(text, "volume.min.x=-2", "volume.min.x=-3");
    const auto problem = ab::makeProblem(parse(text).problems.at(0));
    EXPECT_TRUE(problem.si()->isValid(problem.pdef()->getStartState(0)));
    const auto *checker = dynamic_cast<const ab::MeshCollisionChecker *>(problem.si()->getStateValidityChecker().get());
    ASSERT_NE(checker, nullptr);
    EXPECT_TRUE(checker->collides(checker->pose(se3(problem, 0.2, 0.0, 0.0).get())));  // the robot's tip at 1.35
    EXPECT_FALSE(checker->collides(checker->pose(se3(problem, 0.1, 0.0, 0.0).get()))); // ... at 1.25
}

// The three semantics on known contact cases: a state 0.02 from the wall, and a motion through a wall 0.02 thick
// whose checked states (longest_valid_segment_fraction 0.2: the motion's midpoint) all miss it.
TEST(CfgOmplApp, DiscreteConservativeAndContinuousChecking)
{
    const auto with = [](const std::string &lines)
    { return ab::makeProblem(parse(replaced(thinWallConfig(), "[benchmark]", lines + "[benchmark]")).problems.at(0)); };
    const auto discrete = with("longest_valid_segment_fraction=0.2\n"); // the default semantics
    const auto continuous = with("longest_valid_segment_fraction=0.2\ncollision_checking=continuous\n");
    const auto conservative = with("collision_checking=conservative\n"); // its own resolution
    // The wall's face is at x = 0.29, the cube's at x + 0.1.
    for (const auto *p : {&discrete, &continuous})
    {
        EXPECT_TRUE(p->si()->isValid(se3(*p, 0.17, 0.0, 0.0).get())); // 0.02 short of the wall: valid
        EXPECT_FALSE(p->si()->isValid(se3(*p, 0.2, 0.0, 0.0).get())); // in contact
    }
    EXPECT_FALSE(conservative.si()->isValid(se3(conservative, 0.17, 0.0, 0.0).get())); // within the margin 0.0255
    EXPECT_TRUE(conservative.si()->isValid(se3(conservative, 0.15, 0.0, 0.0).get()));  // 0.04 short: clear of it
    // The conservative resolution is the robot's: a coarser one of the configuration's is refused.
    const std::string e = errorOf(replaced(thinWallConfig(), "[benchmark]",
                                           "collision_checking=conservative\nlongest_valid_segment_fraction=0.2\n"
                                           "[benchmark]"),
                                  true);
    EXPECT_NE(e.find("unit.cfg:26: [problem] longest_valid_segment_fraction: collision_checking=conservative derives"),
              std::string::npos)
        << e;

    // Through the wall, from x = -1.5 to x = 1.0: the discrete check looks at x = -0.25 only and misses the wall.
    const auto through = [](const arcnav::problems::Problem &p)
    { return p.si()->checkMotion(se3(p, -1.5, 0.0, 0.0).get(), se3(p, 1.0, 0.0, 0.0).get()); };
    EXPECT_EQ(
        discrete.space()->validSegmentCount(se3(discrete, -1.5, 0.0, 0.0).get(), se3(discrete, 1.0, 0.0, 0.0).get()),
        2u);
    EXPECT_TRUE(through(discrete));
    EXPECT_FALSE(through(conservative));
    EXPECT_FALSE(through(continuous));
    // Along the wall, 0.02 short of it: clear for every semantics but the conservative one's margin.
    const auto along = [](const arcnav::problems::Problem &p)
    { return p.si()->checkMotion(se3(p, 0.17, -1.5, 0.0).get(), se3(p, 0.17, 1.5, 0.0).get()); };
    EXPECT_TRUE(along(discrete));
    EXPECT_TRUE(along(continuous));
    EXPECT_FALSE(along(conservative));
    // The continuous validator's last valid state lies before the wall.
    std::pair<ob::State *, double> last(continuous.si()->allocState(), 0.0);
    EXPECT_FALSE(continuous.si()->getMotionValidator()->checkMotion(se3(continuous, -1.5, 0.0, 0.0).get(),
                                                                    se3(continuous, 1.0, 0.0, 0.0).get(), last));
    EXPECT_TRUE(continuous.si()->isValid(last.first));
    EXPECT_LT(last.first->as<ob::SE3StateSpace::StateType>()->getX(), 0.19);
    EXPECT_GT(last.second, 0.0);
    EXPECT_LT(last.second, (0.19 + 1.5) / 2.5);
    continuous.si()->freeState(last.first);
}

// OMPL.app's 2D configurations: start and goal with x, y and theta only make an SE(2) problem (or a car's space with
// `statespace`), the robot turned about z, the volume in x and y.
TEST(CfgOmplApp, PlanarConfiguration)
{
    // A 1.0 x 0.2 bar robot (0.1 high) and a wall across x = 0 with a gap 0.4 wide at y in [-0.2, 0.2].
    const std::string robot = writeBoxes("bar2d.obj", {{{-0.5, -0.1, -0.05}, {0.5, 0.1, 0.05}}});
    const std::string world =
        writeBoxes("gap2d.obj", {{{-0.05, -3.0, -0.5}, {0.05, -0.2, 0.5}}, {{-0.05, 0.2, -0.5}, {0.05, 3.0, 0.5}}});
    const std::string text = "[problem]\nname=gap 2d\nrobot=" + robot + "\nworld=" + world +
                             "\nstart.x=-2\nstart.y=1\nstart.theta=1.5707963\ngoal.x=2\ngoal.y=-1\ngoal.theta=0\n"
                             "volume.min.x=-3\nvolume.min.y=-3\nvolume.max.x=3\nvolume.max.y=3\n"
                             "[benchmark]\ntime_limit=5\nmem_limit=1000\nrun_count=2\n[planner]\nrrtconnect=\n";
    const ab::ProblemSet set = parse(text);
    ASSERT_EQ(set.problems.size(), 1u);
    const ab::ProblemSpec &spec = set.problems[0];
    EXPECT_EQ(spec.kind, "se2_mesh");
    EXPECT_EQ(spec.name, "gap_2d");
    EXPECT_TRUE(spec.mesh.planar);
    auto problem = ab::makeProblem(spec);
    ASSERT_NE(std::dynamic_pointer_cast<ob::SE2StateSpace>(problem.space()), nullptr);
    const auto &bounds = problem.space()->as<ob::SE2StateSpace>()->getBounds();
    EXPECT_EQ(bounds.low.size(), 2u);
    EXPECT_DOUBLE_EQ(bounds.high[1], 3.0);
    // In the gap: along x it fits (0.2 wide in a 0.4 gap), turned across it does not.
    EXPECT_TRUE(problem.si()->isValid(se2(problem, 0.0, 0.0, 0.0).get()));
    EXPECT_FALSE(problem.si()->isValid(se2(problem, 0.0, 0.0, M_PI / 2.0).get()));
    EXPECT_FALSE(problem.si()->isValid(se2(problem, 0.0, 1.0, 0.0).get()));
    EXPECT_TRUE(problem.si()->isValid(se2(problem, 0.7, 1.0, M_PI / 2.0).get()));
    // RRTConnect finds a path through the gap.
    auto planner = std::make_shared<og::RRTConnect>(problem.si());
    problem.setup->setPlanner(planner);
    EXPECT_EQ(problem.setup->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);

    // A car's space.
    const ab::ProblemSet dubins =
        parse(replaced(text, "[benchmark]", "statespace=dubins\nturningradius=0.5\n[benchmark]"));
    const auto car = ab::makeProblem(dubins.problems.at(0));
    const auto *space = dynamic_cast<const ob::DubinsStateSpace *>(car.space().get());
    ASSERT_NE(space, nullptr);
    EXPECT_DOUBLE_EQ(space->getBounds().low[0], -3.0);
    // Settings that do not belong to a 2D problem are warned about, not refused.
    const ab::ProblemSet z = parse(replaced(text, "volume.max.y=3\n", "volume.max.y=3\nvolume.max.z=1\n"));
    EXPECT_TRUE(contains(z.warnings, "unit.cfg:15: [problem] volume.max.z: a 2D problem's volume has x and y only"));
}

TEST(CfgOmplApp, Objectives)
{
    const auto objectiveOf = [](const std::string &text)
    { return ab::makeProblem(parse(text).problems.at(0)).pdef()->getOptimizationObjective(); };
    const std::string base = thinWallConfig();
    EXPECT_NE(std::dynamic_pointer_cast<ob::PathLengthOptimizationObjective>(objectiveOf(base)), nullptr);
    const auto clearance = objectiveOf(replaced(base, "[benchmark]", "objective=max_min_clearance\n[benchmark]"));
    EXPECT_NE(std::dynamic_pointer_cast<ob::MaximizeMinClearanceObjective>(clearance), nullptr);
    const auto work =
        objectiveOf(replaced(base, "[benchmark]", "objective=mechanical_work\nobjective.threshold=3\n[benchmark]"));
    EXPECT_NE(std::dynamic_pointer_cast<ob::MechanicalWorkOptimizationObjective>(work), nullptr);
    EXPECT_DOUBLE_EQ(work->getCostThreshold().value(), 3.0);
    // As ompl_benchmark: a planner's problem.objective sets the objective of every planner when [problem] has none,
    // and is warned about when it differs from the one set.
    const std::string perPlanner =
        replaced(base, "rrtconnect=\n", "rrtconnect=\nproblem.objective=max_min_clearance\n");
    EXPECT_NE(std::dynamic_pointer_cast<ob::MaximizeMinClearanceObjective>(objectiveOf(perPlanner)), nullptr);
    const ab::ProblemSet clash = parse(replaced(perPlanner, "[benchmark]", "objective=length\n[benchmark]"));
    EXPECT_TRUE(contains(clash.warnings, "[planner] problem.objective: a planner's own objective 'max_min_clearance'"));
    EXPECT_EQ(clash.problems.at(0).mesh.objective, "length");
    // The clearance objective is maximised: a path along the wall's middle costs less than one close to it.
    const auto problem = ab::makeProblem(
        parse(replaced(base, "[benchmark]", "objective=max_min_clearance\n[benchmark]")).problems.at(0));
    const auto objective = problem.pdef()->getOptimizationObjective();
    EXPECT_TRUE(objective->isCostBetterThan(objective->stateCost(se3(problem, -1.0, 0.0, 0.0).get()),
                                            objective->stateCost(se3(problem, 0.15, 0.0, 0.0).get())));
}

TEST(CfgOmplApp, MalformedConfigurationsOfEachNewKind)
{
    const std::string base = thinWallConfig();
    const auto with = [&base](const std::string &line)
    { return replaced(base, "[benchmark]", line + "\n[benchmark]"); };
    std::string e = errorOf(with("collision_checking=exact"));
    EXPECT_NE(e.find("unit.cfg:25: [problem] collision_checking: unknown collision checking 'exact'; expected "
                     "discrete"),
              std::string::npos)
        << e;
    e = errorOf(with("objective=energy"));
    EXPECT_NE(e.find("[problem] objective: unknown objective 'energy'"), std::string::npos) << e;
    e = errorOf(with("threshold=-1"));
    EXPECT_NE(e.find("[problem] threshold: expected a non-negative number"), std::string::npos) << e;
    e = errorOf(with("sampler=random"));
    EXPECT_NE(e.find("[problem] sampler: unknown sampler 'random'; expected uniform, gaussian"), std::string::npos)
        << e;
    e = errorOf(replaced(base, "time_limit=1\n", "time_limit=1\nsimplify=maybe\n"));
    EXPECT_NE(e.find("[benchmark] simplify: expected 1, 0, true or false, got 'maybe'"), std::string::npos) << e;
    // A key that is neither OMPL.app's nor a parameter of the space information: named, when the problem is built.
    e = errorOf(with("longest_valid_segmnt_fraction=0.1"), true);
    EXPECT_NE(e.find("unit.cfg:25: [problem] longest_valid_segmnt_fraction: unknown key; expected a key of OMPL.app's "
                     "[problem] section, a parameter of the space information"),
              std::string::npos)
        << e;
    EXPECT_NE(e.find("longest_valid_segment_fraction"), std::string::npos) << e; // the list of what it takes
    e = errorOf(with("longest_valid_segment_fraction=lots"), true);
    EXPECT_NE(e.find("unit.cfg:25: [problem] longest_valid_segment_fraction: the space information refuses 'lots'"),
              std::string::npos)
        << e;
    // 2D problems: a state space that does not exist, a 3D problem with 2D settings (warned, as ompl_benchmark
    // ignores them), a pose that is half 2D, half 3D.
    std::string planar = replaced(replaced(base, "start.z=0\n", ""), "goal.z=0\n", "");
    for (const char *key : {"start.axis.x=0\n", "start.axis.y=0\n", "start.axis.z=1\n", "goal.axis.x=0\n",
                            "goal.axis.y=0\n", "goal.axis.z=1\n", "volume.min.z=-2\n", "volume.max.z=2\n"})
        planar = replaced(planar, key, "");
    EXPECT_TRUE(parse(planar).problems.at(0).mesh.planar);
    e = errorOf(replaced(planar, "[benchmark]", "statespace=hovercraft\n[benchmark]"));
    EXPECT_NE(e.find("[problem] statespace: unknown state space 'hovercraft'; expected se2, dubins"), std::string::npos)
        << e;
    e = errorOf(replaced(planar, "[benchmark]", "statespace=dubins\nturningradius=0\n[benchmark]"));
    EXPECT_NE(e.find("[problem] turningradius: expected a positive number"), std::string::npos) << e;
    EXPECT_TRUE(contains(parse(with("statespace=dubins")).warnings, "[problem] statespace: a 2D (car) setting"));
    e = errorOf(replaced(planar, "goal.theta=0\n", "goal.theta=0\ngoal.z=1\n"));
    EXPECT_NE(e.find("[problem] start.z: missing key"), std::string::npos) << e;
    EXPECT_NE(e.find("2D problems start.x, .y and .theta only"), std::string::npos) << e;
    // Planner entries: an empty name, a parameter the planner does not have (a typo stays an error).
    e = errorOf(replaced(base, "rrtconnect=\n", "rrtconnect=\nrrtconnect.name=\n"));
    EXPECT_NE(e.find("[planner] rrtconnect.name: empty name"), std::string::npos) << e;
}
