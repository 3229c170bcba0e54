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

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/bitstar2/datastructures/State.h>
#include <ompl/geometric/planners/bitstar2/datastructures/Tree.h>

#include "TestSupport.h"

namespace ob = ompl::base;
namespace bs = ompl::geometric::bitstar2;
namespace test = arcnav::test;

namespace
{
    constexpr double kCap = 60.0; // seconds, safety only
    constexpr unsigned int kDimension = 16u;
    // The smallest reach of the draws: a fortieth of the cube's maximum extent, sqrt(16).
    const double kSmallestReach = 0.025 * std::sqrt(double(kDimension));

    // A real vector space whose distance is a hundred times the Euclidean one: its sampler's neighbourhoods are far
    // in its own distance.
    class StretchedSpace : public ob::RealVectorStateSpace
    {
    public:
        StretchedSpace() : ob::RealVectorStateSpace(kDimension)
        {
        }
        double distance(const ob::State *a, const ob::State *b) const override
        {
            return 100.0 * ob::RealVectorStateSpace::distance(a, b);
        }
    };

    // [0, 1]^16 cut in two by a wall at x0 in [0.45, 0.55]: no solution, so every batch searches its graph to the
    // end (without the wall, the straight edge solves it). The start at 0.25 and the goal at 0.75 in every
    // coordinate, each with free space around it.
    struct WalledCube
    {
        explicit WalledCube(bool stretched = false, bool wall = true)
        {
            auto space =
                stretched ? std::make_shared<StretchedSpace>() : std::make_shared<ob::RealVectorStateSpace>(kDimension);
            space->setBounds(0.0, 1.0);
            si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker(
                [wall](const ob::State *s)
                {
                    const double x0 = s->as<ob::RealVectorStateSpace::StateType>()->values[0];
                    return !wall || x0 < 0.45 || x0 > 0.55;
                });
            si->setup();
            pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::ScopedState<> start(space), goal(space);
            for (unsigned int i = 0u; i < kDimension; ++i)
            {
                start[i] = 0.25;
                goal[i] = 0.75;
            }
            pdef->setStartAndGoalStates(start, goal);
            pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
        }
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
    };

    // Plans until the given batch starts.
    void planUntilBatch(test::Planner &planner, double batch)
    {
        const ob::PlannerTerminationCondition untilBatch(
            [&planner, batch] { return test::progressDouble(planner, "batches INTEGER") >= batch; });
        const ob::PlannerStatus status = planner.solve(test::either(untilBatch, test::safetyCap(kCap)));
        ASSERT_EQ(ob::PlannerStatus::StatusType(status), ob::PlannerStatus::TIMEOUT) << status.asString();
        ASSERT_GE(test::progressDouble(planner, "batches INTEGER"), batch) << "stopped by the safety cap";
    }

    // The vertices of the tree with this tag (1 forward, 2 reverse) within max-norm distance r of the point whose
    // coordinates are all c, the root itself not counted.
    unsigned int verticesNear(const test::Planner &planner, const ob::SpaceInformationPtr &si, int tag, double c,
                              double r)
    {
        ob::PlannerData data(si);
        planner.getPlannerData(data);
        unsigned int near = 0u;
        for (unsigned int i = 0u; i < data.numVertices(); ++i)
        {
            const ob::PlannerDataVertex &vertex = data.getVertex(i);
            if (vertex.getTag() != tag)
                continue;
            const double *x = vertex.getState()->as<ob::RealVectorStateSpace::StateType>()->values;
            double farthest = 0.0;
            for (unsigned int k = 0u; k < kDimension; ++k)
                farthest = std::max(farthest, std::abs(x[k] - c));
            if (farthest > 0.0 && farthest <= r)
                ++near;
        }
        return near;
    }
    // Both trees hold this many vertices within the smallest reach of their root (start at 0.25, goal at 0.75).
    void expectVerticesNearEachRoot(const test::Planner &planner, const WalledCube &cube, unsigned int expected)
    {
        EXPECT_EQ(verticesNear(planner, cube.si, 1, 0.25, kSmallestReach), expected) << "forward";
        EXPECT_EQ(verticesNear(planner, cube.si, 2, 0.75, kSmallestReach), expected) << "reverse";
    }
} // namespace

TEST(BITstar2RootDraws, TheFirstBatchHoldsStatesDrawnNearEachRootAtItsSmallestReach)
{
    // Ten draws near each root, at a tenth, a twentieth and a fortieth of the extent in turn: three of them within a
    // fortieth (0.1 here) of their root in every coordinate, where a uniform sample lands with probability 0.2^16.
    // Free space all round, so each joins its root's tree in the first batch's search.
    for (const unsigned int draws : {10u, 0u})
    {
        WalledCube cube;
        test::Planner planner(cube.si);
        planner.setProblemDefinition(cube.pdef);
        planner.setRootDraws(draws);
        planner.setStuckTreeDrawsPerBatch(0u);
        planUntilBatch(planner, 2.0);
        const unsigned int expected = draws == 0u ? 0u : 3u;
        SCOPED_TRACE(std::to_string(draws) + " draws");
        expectVerticesNearEachRoot(planner, cube, expected);
    }
}

TEST(BITstar2RootDraws, ADrawFarFromItsRootInTheSpacesDistanceIsDropped)
{
    // In the stretched space every draw is a hundred times its reach from its root in the space's own distance, past
    // the box's diagonal (four times the reach here): none is kept, and none is checked.
    WalledCube cube(true);
    test::Planner planner(cube.si);
    planner.setProblemDefinition(cube.pdef);
    planner.setStuckTreeDrawsPerBatch(0u);
    planUntilBatch(planner, 2.0);
    expectVerticesNearEachRoot(planner, cube, 0u);
}

TEST(BITstar2RootDraws, NoDrawsWhereTheFirstBatchSolvesTheProblem)
{
    // Without the wall the first batch's search finds the straight edge: the draws, which come when that search ends
    // without a solution, are never made, and the planner checks the states the planner without them checks.
    double stateChecks[2] = {0.0, 0.0};
    for (const unsigned int draws : {10u, 0u})
    {
        WalledCube open(false, false);
        test::Planner planner(open.si);
        planner.setProblemDefinition(open.pdef);
        planner.setRootDraws(draws);
        ASSERT_EQ(planner.solve(test::firstSolutionOrCap(open.pdef, kCap)), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(test::progressDouble(planner, "batches INTEGER"), 1.0) << draws << " draws";
        stateChecks[draws == 0u ? 1 : 0] = test::progressDouble(planner, "state collision checks INTEGER");
    }
    EXPECT_EQ(stateChecks[0], stateChecks[1]);
}

TEST(BITstar2RootDraws, OnlyTheFirstBatchOfEachQueryDraws)
{
    // Six batches later the roots have still only their three nearest draws; a new query after clear() has its own.
    WalledCube cube;
    test::Planner planner(cube.si);
    planner.setProblemDefinition(cube.pdef);
    planner.setStuckTreeDrawsPerBatch(0u);
    planUntilBatch(planner, 7.0);
    expectVerticesNearEachRoot(planner, cube, 3u);
    planner.clear();
    planUntilBatch(planner, 2.0);
    expectVerticesNearEachRoot(planner, cube, 3u);
}

TEST(BITstar2RootDraws, AStateDrawnNearARootIsNoGrowthOfItsTree)
{
    // A tree counts as stuck when a batch that brought uniform samples gave it no vertex: a state drawn near its root
    // joining it says nothing about whether it reaches them.
    const ob::SpaceInformationPtr si = test::unitSquare([](double, double) { return true; }, 0.01);
    test::Planner planner(si);
    bs::Tree tree(bs::Direction::FORWARD);
    tree.setup(&planner, std::make_shared<ob::PathLengthOptimizationObjective>(si));
    std::vector<std::unique_ptr<bs::State>> states;
    for (std::size_t i = 0u; i < 3u; ++i)
        states.push_back(std::make_unique<bs::State>(si->allocState(), i));
    states[1]->drawnNearRoot = true;
    tree.addRoot(states[0].get());
    tree.resetGrowth();
    tree.connect(states[0].get(), states[1].get(), ob::Cost(1.0));
    EXPECT_EQ(tree.growth(), 0u);
    tree.connect(states[0].get(), states[2].get(), ob::Cost(1.0));
    EXPECT_EQ(tree.growth(), 1u);
    for (const auto &state : states)
    {
        if (state->inTree(bs::Direction::FORWARD))
            state->leaveTree(bs::Direction::FORWARD);
        si->freeState(state->raw());
    }
}
