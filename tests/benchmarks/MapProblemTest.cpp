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

// The 3D-map problems of the runner (kinds octomap and sim_world): the voxelized simulator worlds, the shipped
// maps3d.yaml set, and a planned path checked against the true world.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <arcnav/problems/MapProblems.h>
#include <arcnav/world/StateSpaces.h>

#include "arcnav/benchmark/Config.h"
#include "arcnav/benchmark/ProblemFactory.h"

namespace ab = arcnav::benchmark;
namespace ap = arcnav::problems;
namespace ob = ompl::base;

namespace
{
    // Occupied, free, or unknown (nullptr) at a point.
    int occupancy(const octomap::OcTree &tree, double x, double y, double z)
    {
        const octomap::OcTreeNode *node = tree.search(x, y, z);
        if (node == nullptr)
            return -1;
        return tree.isNodeOccupied(node) ? 1 : 0;
    }

    arcnav::sim::World oneBox()
    {
        return arcnav::sim::parseWorld(R"(name: one_box
floor: true
objects:
  - {type: box, name: crate, center: [1.0, 1.0, 0.25], size: [0.5, 0.5, 0.5]}
  - {type: box, name: post, center: [3.0, 3.0, 1.0], size: [0.1, 0.1, 2.0]}
people:
  - {name: person, start: [2.0, 1.0], end: [2.0, 3.0], speed: 1.0, start_time: 0.0}
)");
    }
} // namespace

TEST(MapProblems, VoxelizedWorldIsKnownEverywhereAndOccupiedExactlyNearTheObjects)
{
    const auto tree = ap::voxelizeWorld(oneBox(), 0.1);
    EXPECT_DOUBLE_EQ(tree->getResolution(), 0.1);
    EXPECT_EQ(occupancy(*tree, 1.0, 1.0, 0.25), 1);   // inside the crate
    EXPECT_EQ(occupancy(*tree, 1.22, 1.0, 0.45), 1);  // just inside its face and below its top
    EXPECT_EQ(occupancy(*tree, 1.0, 1.0, 0.65), 0);   // above it
    EXPECT_EQ(occupancy(*tree, 1.45, 1.0, 0.25), 0);  // two voxels beside it
    EXPECT_EQ(occupancy(*tree, 2.0, 2.0, 1.0), 0);    // where the person walks: people are not in a static map
    EXPECT_EQ(occupancy(*tree, 3.0, 3.0, 1.95), 1);   // the thin post, near its top
    EXPECT_EQ(occupancy(*tree, 2.0, 2.0, -0.05), 1);  // the floor layer
    EXPECT_EQ(occupancy(*tree, 2.0, 2.0, -0.25), -1); // nothing below the floor
    EXPECT_EQ(occupancy(*tree, 5.0, 5.0, 1.0), -1);   // outside the world's bounds

    arcnav::sim::World noFloor = oneBox();
    noFloor.floor = false;
    EXPECT_EQ(occupancy(*ap::voxelizeWorld(noFloor, 0.1), 2.0, 2.0, -0.05), -1);

    EXPECT_THROW(ap::voxelizeWorld(oneBox(), 0.0), std::invalid_argument);
    EXPECT_THROW(ap::voxelizeWorld(oneBox(), 2.0), std::invalid_argument);
    EXPECT_THROW(ap::voxelizeWorld(arcnav::sim::World(), 0.1), std::invalid_argument);
}

TEST(MapProblems, VoxelizedLabHasTableTopsAboveFreeSpace)
{
    const auto tree = ap::voxelizeWorld(arcnav::sim::namedWorld("lab"), 0.05);
    EXPECT_EQ(occupancy(*tree, 2.5, 6.0, 0.73), 1);  // table_a's top (0.75 m)
    EXPECT_EQ(occupancy(*tree, 2.5, 6.0, 0.40), 0);  // under it, between its legs
    EXPECT_EQ(occupancy(*tree, 4.0, 2.0, 1.00), 0);  // the free strip
    EXPECT_EQ(occupancy(*tree, 10.02, 4.0, 1.0), 1); // the east wall
    EXPECT_THROW(arcnav::sim::namedWorld("kitchen"), std::runtime_error);
}

TEST(MapProblems, BadOptionsNameTheOption)
{
    const auto tree = ap::voxelizeWorld(oneBox(), 0.1);
    ap::MapProblemOptions options;
    options.start = {1.0, 2.5, 1.0}; // the world's bounds are [0.75, 3.05] x [0.75, 3.05] x [0, 2]
    options.goal = {2.5, 1.0, 1.0};
    EXPECT_NO_THROW(ap::makeMapProblem(*tree, options, "ok"));
    auto messageOf = [&tree](const ap::MapProblemOptions &o)
    {
        try
        {
            ap::makeMapProblem(*tree, o, "bad");
        }
        catch (const std::invalid_argument &e)
        {
            return std::string(e.what());
        }
        return std::string();
    };
    auto bad = options;
    bad.space = "se4";
    EXPECT_NE(messageOf(bad).find("space"), std::string::npos) << messageOf(bad);
    bad = options;
    bad.robot = "cone:1";
    EXPECT_NE(messageOf(bad).find("robot"), std::string::npos) << messageOf(bad);
    bad = options;
    bad.unknown = "maybe";
    EXPECT_NE(messageOf(bad).find("unknown"), std::string::npos) << messageOf(bad);
    bad = options;
    bad.goal = {1.0, 1.0, 0.25}; // inside the crate
    EXPECT_NE(messageOf(bad).find("goal: expected a collision-free pose"), std::string::npos) << messageOf(bad);
    bad = options;
    bad.start = {9.0, 9.0, 1.0};
    EXPECT_NE(messageOf(bad).find("start: expected a pose inside the map's known bounds"), std::string::npos)
        << messageOf(bad);
    bad = options;
    bad.start = {1.0, 2.0};
    EXPECT_NE(messageOf(bad).find("start"), std::string::npos) << messageOf(bad);
}

TEST(MapProblems, ShippedSetBuildsEveryProblemWithValidEnds)
{
    const ab::ProblemSet set =
        ab::loadProblemSet(std::string(ARCNAV_SOURCE_DIR) + "/benchmarks/problems/sets/maps3d.yaml");
    ASSERT_EQ(set.problems.size(), 5u);
    for (const auto &spec : set.problems)
    {
        SCOPED_TRACE(spec.name);
        const auto problem = ab::makeProblem(spec);
        EXPECT_EQ(problem.name, spec.name);
        ASSERT_EQ(problem.pdef()->getStartStateCount(), 1u);
        EXPECT_TRUE(problem.si()->isValid(problem.pdef()->getStartState(0)));
        EXPECT_GT(problem.si()->distance(problem.pdef()->getStartState(0),
                                         problem.pdef()->getGoal()->as<ob::GoalState>()->getState()),
                  5.0); // none of them is a short hop
    }
}

// The ground robot's path in the lab, planned on the voxelized map, keeps the whole box out of every true object:
// the voxelization is conservative, and the motion validator checks motions continuously.
TEST(MapProblems, LabGroundPathIsCollisionFreeInTheTrueWorld)
{
    const ab::ProblemSet set =
        ab::loadProblemSet(std::string(ARCNAV_SOURCE_DIR) + "/benchmarks/problems/sets/maps3d.yaml");
    const auto spec = std::find_if(set.problems.begin(), set.problems.end(),
                                   [](const ab::ProblemSpec &p) { return p.name == "lab_ground"; });
    ASSERT_NE(spec, set.problems.end());
    const auto problem = ab::makeProblem(*spec);
    auto planner = std::make_shared<ompl::geometric::RRTConnect>(problem.si());
    planner->setProblemDefinition(problem.pdef());
    ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::EXACT_SOLUTION);
    auto path = *problem.pdef()->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    path.interpolate(static_cast<unsigned int>(std::ceil(path.length() / 0.02)));

    arcnav::sim::World truth = arcnav::sim::namedWorld("lab");
    truth.people.clear();                           // not in the static map
    const double height = spec->map.options.height; // body frame height; the box is 0.5 x 0.4 x 0.8 about it
    unsigned int points = 0u;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const auto pose = arcnav::poseFromState(arcnav::SpaceKind::SE2, path.getState(i), height);
        for (double bx = -0.25; bx <= 0.25 + 1e-9; bx += 0.05)
            for (double by = -0.2; by <= 0.2 + 1e-9; by += 0.05)
                for (double bz = -0.4; bz <= 0.4 + 1e-9; bz += 0.1)
                {
                    const Eigen::Vector3d p = pose * Eigen::Vector3d(bx, by, bz);
                    ASSERT_GT(truth.clearance(p.x(), p.y(), p.z(), p.z()), 0.0)
                        << "state " << i << " body point (" << bx << ", " << by << ", " << bz << ") at (" << p.x()
                        << ", " << p.y() << ", " << p.z() << ") is inside an object";
                    ++points;
                }
    }
    EXPECT_GT(points, 1000u);
}
