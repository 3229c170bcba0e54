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

// 2BIT* finds valid solutions: a 2D grid map, random box worlds in R^2, R^4 and R^8, a narrow wall gap in R^4,
// several start states, a goal of many states, SE(2), SE(3) and (asymmetric) Dubins spaces, and every
// connection strategy. Every returned path is re-validated by the test (TestSupport.h: isValidSolution).
#include <random>
#include <tuple>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/PlannerData.h>

#include "TestSupport.h"

using namespace arcnav;
using arcnav::test::ob::PlannerStatus;
namespace ob = ompl::base;

namespace
{
    constexpr double kCap = 60.0; // seconds, safety only

    // Solves to the first exact solution and checks it, then goes on for a fixed number of termination-condition
    // evaluations (rewiring, new batches) and checks the improved path too.
    void solveAndCheck(const problems::Problem &problem, test::Planner &planner, std::size_t moreEvaluations = 300u)
    {
        PlannerStatus status = planner.solve(test::firstSolutionOrCap(problem.pdef(), kCap));
        ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION)
            << problem.name << ": " << status.asString();
        auto path = test::solutionPath(problem.pdef());
        ASSERT_NE(path, nullptr);
        EXPECT_TRUE(test::isValidSolution(problem, *path)) << problem.name << ", first solution";

        status = planner.solve(test::either(test::evaluationLimit(moreEvaluations), test::safetyCap(kCap)));
        ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION)
            << problem.name << ": " << status.asString();
        path = test::solutionPath(problem.pdef());
        ASSERT_NE(path, nullptr);
        EXPECT_TRUE(test::isValidSolution(problem, *path)) << problem.name << ", improved solution";
    }

    // A valid state drawn uniformly from the given box of R^n (own generator, so OMPL's RNG is untouched).
    ob::ScopedState<> validStateIn(const problems::Problem &problem, std::mt19937 &gen, const std::vector<double> &lo,
                                   const std::vector<double> &hi)
    {
        ob::ScopedState<> state(problem.space());
        for (int attempt = 0; attempt < 100000; ++attempt)
        {
            for (std::size_t i = 0; i < lo.size(); ++i)
                state[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(gen);
            if (problem.si()->isValid(state.get()))
                return state;
        }
        throw std::runtime_error("no valid state found in the requested box");
    }
} // namespace

TEST(BITstar2, SolvesTwoDimensionalGridMap)
{
    const problems::Problem problem = problems::makeGridMap(problems::defaultGridMapRows());
    auto planner = test::makePlanner(problem);
    solveAndCheck(problem, *planner);
}

class BITstar2RandomBoxes : public ::testing::TestWithParam<std::tuple<unsigned int, std::uint32_t>>
{
};

TEST_P(BITstar2RandomBoxes, SolvesRandomBoxWorld)
{
    const problems::Problem problem = problems::makeRandomBoxWorld(std::get<0>(GetParam()), std::get<1>(GetParam()));
    auto planner = test::makePlanner(problem);
    solveAndCheck(problem, *planner);
}

namespace
{
    std::string boxWorldName(const ::testing::TestParamInfo<BITstar2RandomBoxes::ParamType> &info)
    {
        return "r" + std::to_string(std::get<0>(info.param)) + "_seed" + std::to_string(std::get<1>(info.param));
    }
} // namespace

INSTANTIATE_TEST_SUITE_P(R2, BITstar2RandomBoxes,
                         ::testing::Combine(::testing::Values(2u), ::testing::Values(1u, 2u, 3u)), boxWorldName);
INSTANTIATE_TEST_SUITE_P(R4, BITstar2RandomBoxes,
                         ::testing::Combine(::testing::Values(4u), ::testing::Values(1u, 2u, 3u)), boxWorldName);
INSTANTIATE_TEST_SUITE_P(R8, BITstar2RandomBoxes, ::testing::Combine(::testing::Values(8u), ::testing::Values(1u, 2u)),
                         boxWorldName);

TEST(BITstar2, SolvesNarrowWallGapInR4)
{
    const problems::Problem problem = problems::makeWallGap(4u);
    auto planner = test::makePlanner(problem);
    solveAndCheck(problem, *planner);
}

TEST(BITstar2, SolutionStartsAtOneOfSeveralStartStates)
{
    // Two starts on the left of a wall, the goal on the right.
    const problems::Problem problem = problems::makeWallGap(2u);
    ob::ScopedState<> second(problem.space());
    second[0] = 0.1;
    second[1] = 0.9;
    ASSERT_TRUE(problem.si()->isValid(second.get()));
    problem.pdef()->addStartState(second);
    ASSERT_EQ(problem.pdef()->getStartStateCount(), 2u);

    auto planner = test::makePlanner(problem);
    solveAndCheck(problem, *planner);

    // Both starts are roots of the forward tree.
    ob::PlannerData data(problem.si());
    planner->getPlannerData(data);
    EXPECT_EQ(data.numStartVertices(), 2u);
}

TEST(BITstar2, ReachesOneOfTwentyGoalStates)
{
    const problems::Problem problem = problems::makeWallGap(2u);
    std::mt19937 gen(20u);
    auto goals = std::make_shared<ob::GoalStates>(problem.si());
    for (int i = 0; i < 20; ++i)
        goals->addState(validStateIn(problem, gen, {0.6, 0.05}, {0.95, 0.95}));
    problem.pdef()->setGoal(goals);

    auto planner = test::makePlanner(problem);
    solveAndCheck(problem, *planner);

    auto path = test::solutionPath(problem.pdef());
    ASSERT_NE(path, nullptr);
    const ob::State *last = path->getState(path->getStateCount() - 1u);
    bool endsAtAGoalState = false;
    for (std::size_t i = 0; i < goals->getStateCount(); ++i)
        endsAtAGoalState = endsAtAGoalState || test::sameState(problem.si(), last, goals->getState(i));
    EXPECT_TRUE(endsAtAGoalState);

    ob::PlannerData data(problem.si());
    planner->getPlannerData(data);
    EXPECT_GE(data.numGoalVertices(), 1u);
}

namespace
{
    // For spaces where the planner's search direction matters: the path is checked in start -> goal order
    // (isValidSolution), and the planner's own best cost must equal the cost of the path summed in that order, which
    // fails if reverse-tree edges were costed goal -> start.
    void expectDirectedSolution(const problems::Problem &problem)
    {
        auto planner = test::makePlanner(problem);
        solveAndCheck(problem, *planner);
        auto path = test::solutionPath(problem.pdef());
        ASSERT_NE(path, nullptr);
        double forwardCost = 0.0;
        for (std::size_t i = 0; i + 1u < path->getStateCount(); ++i)
            forwardCost += problem.si()->distance(path->getState(i), path->getState(i + 1u));
        EXPECT_NEAR(planner->bestCost().value(), forwardCost, 1e-9 * std::max(1.0, forwardCost)) << problem.name;
    }
} // namespace

TEST(BITstar2, SE2PathsAreValidFromStartToGoal)
{
    expectDirectedSolution(problems::makeSE2BoxWorld(1u));
}

TEST(BITstar2, SE3PathsAreValidFromStartToGoal)
{
    expectDirectedSolution(problems::makeSE3BoxWorld(1u));
}

TEST(BITstar2, DubinsPathsAreValidFromStartToGoal)
{
    for (std::uint32_t seed : {1u, 2u})
    {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const problems::Problem problem = problems::makeDubinsBoxWorld(seed);
        ASSERT_FALSE(problem.space()->hasSymmetricDistance());
        expectDirectedSolution(problem);
    }
}

class BITstar2ConnectionStrategy : public ::testing::TestWithParam<std::string>
{
};

TEST_P(BITstar2ConnectionStrategy, FindsSolutions)
{
    for (std::uint32_t seed : {1u, 2u})
    {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const problems::Problem problem = problems::makeRandomBoxWorld(4u, seed);
        auto planner = test::makePlanner(problem);
        // Once through the parameter interface, once through the setter.
        if (seed == 1u)
            ASSERT_TRUE(planner->params().setParam("connection_strategy", GetParam()));
        else
            planner->setConnectionStrategy(GetParam());
        ASSERT_EQ(planner->getConnectionStrategy(), GetParam());
        solveAndCheck(problem, *planner);
        EXPECT_GT(test::progressDouble(*planner, "connection attempts INTEGER"), 0.0);
    }
}

INSTANTIATE_TEST_SUITE_P(AllStrategies, BITstar2ConnectionStrategy, ::testing::ValuesIn(test::connectionStrategies()),
                         [](const ::testing::TestParamInfo<std::string> &info) { return info.param; });
