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

// Shortening each new solution: bitstar2::shortcutPath() on hand-made paths, and the planner's published solutions
// with and without it around a square block whose optimal path is known.
#include <algorithm>
#include <cmath>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/bitstar2/datastructures/PathShortcut.h>

#include "TestSupport.h"

using namespace arcnav;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    constexpr double kCap = 60.0; // seconds, safety only

    // The unit square with the block [0.4, 0.6]^2; checked every 0.002 of the diagonal.
    ob::SpaceInformationPtr blockSpace()
    {
        return test::unitSquare([](double x, double y) { return !(x >= 0.4 && x <= 0.6 && y >= 0.4 && y <= 0.6); },
                                0.002);
    }

    og::PathGeometric pathThrough(const ob::SpaceInformationPtr &si, const std::vector<std::array<double, 2>> &points)
    {
        og::PathGeometric path(si);
        ob::ScopedState<> state(si);
        for (const auto &p : points)
        {
            state[0] = p[0];
            state[1] = p[1];
            path.append(state.get());
        }
        return path;
    }

    // Start (0.1, 0.5), goal (0.9, 0.5): the shortest path touches the block's corners (0.4, 0.6) and (0.6, 0.6)
    // (or their mirror images).
    const double kOptimum = 2.0 * std::hypot(0.3, 0.1) + 0.2;

    bool everySegmentValid(const og::PathGeometric &path)
    {
        const auto &si = path.getSpaceInformation();
        for (std::size_t i = 0u; i + 1u < path.getStateCount(); ++i)
            if (!si->checkMotion(path.getState(i), path.getState(i + 1u)))
                return false;
        return true;
    }
} // namespace

TEST(BITstar2Shortcut, ShortensAZigZagAroundABlockWithoutCrossingIt)
{
    const ob::SpaceInformationPtr si = blockSpace();
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    ompl::RNG rng(7u);
    for (int trial = 0; trial < 20; ++trial)
    {
        og::PathGeometric path =
            pathThrough(si, {{0.1, 0.5}, {0.2, 0.9}, {0.3, 0.65}, {0.5, 0.95}, {0.7, 0.65}, {0.8, 0.9}, {0.9, 0.5}});
        ASSERT_TRUE(everySegmentValid(path));
        const double before = path.length();
        const double after =
            og::bitstar2::shortcutPath(path, objective, 200u, rng, ob::plannerNonTerminatingCondition()).value();
        EXPECT_NEAR(after, path.length(), 1e-12);
        EXPECT_TRUE(everySegmentValid(path)) << "trial " << trial;
        EXPECT_LT(after, 0.8 * before) << "trial " << trial;
        // A discretely checked motion may cut a corner between the states it looks at, by far less than 1e-4 here.
        EXPECT_GE(after, kOptimum - 1e-4) << "trial " << trial << ": shorter than the optimum, so through the block";
        ASSERT_GE(path.getStateCount(), 2u);
        EXPECT_EQ(path.getState(0u)->as<ob::RealVectorStateSpace::StateType>()->values[0], 0.1);
        EXPECT_EQ(path.getState(path.getStateCount() - 1u)->as<ob::RealVectorStateSpace::StateType>()->values[0], 0.9);
    }
}

TEST(BITstar2Shortcut, NoAttemptsLeaveThePathAsItIs)
{
    const ob::SpaceInformationPtr si = blockSpace();
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    ompl::RNG rng(7u);
    og::PathGeometric path = pathThrough(si, {{0.1, 0.5}, {0.2, 0.9}, {0.8, 0.9}, {0.9, 0.5}});
    const double before = path.length();
    EXPECT_DOUBLE_EQ(og::bitstar2::shortcutPath(path, objective, 0u, rng, ob::plannerNonTerminatingCondition()).value(),
                     before);
    EXPECT_EQ(path.getStateCount(), 4u);
}

TEST(BITstar2Shortcut, NoAttemptStartsOnceTheTerminationConditionHolds)
{
    // The planner's termination condition bounds the shortening of a solution found just before it: with it already
    // met, a million attempts leave the path as it is (200 shorten it by a fifth, above).
    const ob::SpaceInformationPtr si = blockSpace();
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    ompl::RNG rng(7u);
    og::PathGeometric path =
        pathThrough(si, {{0.1, 0.5}, {0.2, 0.9}, {0.3, 0.65}, {0.5, 0.95}, {0.7, 0.65}, {0.8, 0.9}, {0.9, 0.5}});
    const double before = path.length();
    EXPECT_DOUBLE_EQ(
        og::bitstar2::shortcutPath(path, objective, 1000000u, rng, ob::plannerAlwaysTerminatingCondition()).value(),
        before);
    EXPECT_EQ(path.getStateCount(), 7u);
}

TEST(BITstar2Shortcut, FirstSolutionIsPublishedAsFoundThenShortened)
{
    // Ten queries with and ten without shortcuts, each a solve() until the first solution and then one of a single
    // iteration: the first report is the graph's path (the first solve's condition holds before a shortcut starts);
    // the next solve() begins by shortening it, and the shortened path (when a shortcut improves it) is reported and
    // valid; the median is within 5 % of the optimum, the graph's own first paths' is not.
    const ob::SpaceInformationPtr si = blockSpace();
    std::vector<double> withShortcuts;
    std::vector<double> without;
    int shortened = 0;
    for (const unsigned int shortcuts : {100u, 0u})
        for (int query = 0; query < 10; ++query)
        {
            SCOPED_TRACE("shortcuts " + std::to_string(shortcuts) + ", query " + std::to_string(query));
            const ob::ProblemDefinitionPtr pdef = test::squareProblem(
                si, {0.1, 0.5}, {0.9, 0.5}, std::make_shared<ob::PathLengthOptimizationObjective>(si));
            std::vector<double> reported;
            pdef->setIntermediateSolutionCallback(
                [&reported](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost &cost)
                { reported.push_back(cost.value()); });
            auto planner = std::make_shared<test::Planner>(si);
            planner->setProblemDefinition(pdef);
            planner->setSolutionShortcuts(shortcuts);
            ASSERT_EQ(planner->solve(test::firstSolutionOrCap(pdef, kCap)), ob::PlannerStatus::EXACT_SOLUTION);
            ASSERT_EQ(reported.size(), 1u);
            const double iterations = test::progressDouble(*planner, "iterations INTEGER");
            const ob::PlannerStatus status = planner->solve(ob::PlannerTerminationCondition(
                [&] { return test::progressDouble(*planner, "iterations INTEGER") > iterations; }));
            ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
            const double published = test::solutionCost(pdef);
            EXPECT_NEAR(planner->bestCost().value(), published, 1e-9);
            EXPECT_TRUE(everySegmentValid(*pdef->getSolutionPath()->as<og::PathGeometric>()));
            EXPECT_GE(published, kOptimum - 1e-4);
            if (shortcuts > 0u)
            {
                // A first path that no shortcut improves (one bend at a corner) is reported once.
                EXPECT_LE(reported.size(), 2u);
                if (reported.size() == 2u)
                {
                    EXPECT_LT(reported.back(), reported.front());
                    ++shortened;
                }
                withShortcuts.push_back(published);
            }
            else
            {
                EXPECT_EQ(reported.size(), 1u);
                without.push_back(published);
            }
        }
    EXPECT_GE(shortened, 5) << "most first solutions bend more than once, and a shortcut improves them";
    std::sort(withShortcuts.begin(), withShortcuts.end());
    std::sort(without.begin(), without.end());
    EXPECT_LT(withShortcuts[5], 1.05 * kOptimum);
    EXPECT_GT(without[5], 1.05 * kOptimum);
}
