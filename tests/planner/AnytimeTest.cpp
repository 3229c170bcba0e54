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

// 2BIT* as an anytime, re-entrant planner: converges to a known optimum, reports the cost it publishes, never
// returns a worse path on a repeated solve(), works after clear(), and survives many solves with changing problem
// definitions without growing memory.
#include <array>
#include <cmath>
#include <iostream>
#include <random>
#include <tuple>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <ompl/util/String.h>

#include "TestSupport.h"

using namespace arcnav;
namespace ob = ompl::base;
using ob::PlannerStatus;

namespace
{
    constexpr double kCap = 60.0; // seconds, safety only

    void expectNearRelative(double actual, double expected, double relative, const std::string &what)
    {
        EXPECT_NEAR(actual, expected, relative * std::max(1.0, std::abs(expected))) << what;
    }
} // namespace

TEST(BITstar2, ConvergesToWithinHalfAPercentOfAnalyticOptimum)
{
    const problems::Problem problem = problems::makeCornerWorld();
    ASSERT_TRUE(std::isfinite(problem.optimalCost));
    const double target = 1.005 * problem.optimalCost;
    auto planner = test::makePlanner(problem);
    const ob::ProblemDefinitionPtr pdef = problem.pdef();

    // Runs until the published cost is within 0.5 % (the condition under test), with a generous safety cap.
    const ob::PlannerTerminationCondition withinHalfAPercent([pdef, target]
                                                             { return test::solutionCost(pdef) <= target; });
    const PlannerStatus status = planner->solve(test::either(withinHalfAPercent, test::safetyCap(kCap)));
    ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();

    auto path = test::solutionPath(pdef);
    ASSERT_NE(path, nullptr);
    EXPECT_TRUE(test::isValidSolution(problem, *path));
    const double cost = test::solutionCost(pdef);
    EXPECT_LE(cost, target) << "optimum " << problem.optimalCost;
    // No valid path beats the true optimum (the planner's inflated corner may be grazed, the true one not).
    EXPECT_GE(cost, problem.trueOptimalCost * (1.0 - 1e-9));
}

TEST(BITstar2, ProgressBestCostEqualsPublishedPathCost)
{
    const problems::Problem problem = problems::makeRandomBoxWorld(4u, 1u);
    auto planner = test::makePlanner(problem);
    const ob::ProblemDefinitionPtr pdef = problem.pdef();

    PlannerStatus status = planner->solve(test::firstSolutionOrCap(pdef, kCap));
    ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();
    for (int round = 0; round < 6; ++round)
    {
        SCOPED_TRACE("round " + std::to_string(round));
        const double published = pdef->getSolutionPath()->cost(pdef->getOptimizationObjective()).value();
        // The progress property is text written with ompl::toString (OMPL's convention, 6 significant digits in
        // 1.5.2): it must be the published cost written the same way. The planner's own value must match to
        // rounding.
        EXPECT_EQ(test::progressValue(*planner, "best cost DOUBLE"), ompl::toString(published));
        expectNearRelative(planner->bestCost().value(), published, 1e-9, "bestCost() vs published path cost");
        status = planner->solve(test::either(test::evaluationLimit(200u), test::safetyCap(kCap)));
        ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();
    }
}

TEST(BITstar2, RepeatedSolveNeverRaisesCost)
{
    const problems::Problem problem = problems::makeRandomBoxWorld(2u, 2u);
    auto planner = test::makePlanner(problem);
    // The search's own improvements: a shortened first solution leaves few within these slices (costs never
    // rising with shortcuts is checked on every optimizing planner of the registry, OptimizingPlannersTest.cpp).
    planner->setSolutionShortcuts(0u);
    const ob::ProblemDefinitionPtr pdef = problem.pdef();

    // Costs the planner reports through the intermediate-solution callback (called from the solving thread).
    std::vector<double> reported;
    pdef->setIntermediateSolutionCallback([&reported](const ob::Planner *, const std::vector<const ob::State *> &,
                                                      const ob::Cost &cost) { reported.push_back(cost.value()); });

    PlannerStatus status = planner->solve(test::firstSolutionOrCap(pdef, kCap));
    ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();
    const double first = test::solutionCost(pdef);
    double previous = first;
    for (int round = 0; round < 15; ++round)
    {
        SCOPED_TRACE("round " + std::to_string(round));
        status = planner->solve(test::either(test::evaluationLimit(150u), test::safetyCap(kCap)));
        ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();
        const double cost = test::solutionCost(pdef);
        EXPECT_LE(cost, previous * (1.0 + 1e-12));
        auto path = test::solutionPath(pdef);
        ASSERT_NE(path, nullptr);
        EXPECT_TRUE(test::isValidSolution(problem, *path));
        previous = cost;
    }
    // solve() continues from where it stopped, so a dozen more slices improve on the first solution.
    EXPECT_LT(previous, first);

    ASSERT_FALSE(reported.empty()) << "the intermediate-solution callback was never called";
    for (std::size_t i = 1; i < reported.size(); ++i)
        EXPECT_LE(reported[i], reported[i - 1] * (1.0 + 1e-12)) << "report " << i;
    expectNearRelative(reported.back(), previous, 1e-9, "last reported cost vs published path cost");
}

TEST(BITstar2, ClearThenSolveWorks)
{
    const problems::Problem problem = problems::makeRandomBoxWorld(2u, 3u);
    auto planner = test::makePlanner(problem);
    const ob::ProblemDefinitionPtr pdef = problem.pdef();
    planner->clear(); // before setup(): must be harmless

    for (int round = 0; round < 3; ++round)
    {
        SCOPED_TRACE("round " + std::to_string(round));
        const PlannerStatus status = planner->solve(test::firstSolutionOrCap(pdef, kCap));
        ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();
        auto path = test::solutionPath(pdef);
        ASSERT_NE(path, nullptr);
        EXPECT_TRUE(test::isValidSolution(problem, *path));

        planner->clear();
        pdef->clearSolutionPaths();
        // clear() forgets the search, the solution and the counters.
        EXPECT_EQ(test::progressValue(*planner, "iterations INTEGER"), "0");
        EXPECT_TRUE(std::isinf(test::progressDouble(*planner, "best cost DOUBLE")));
    }
}

// clear() keeps the planner set up (sampler and nearest-neighbour structures); a query changed in place (a start
// moved, not a new problem definition) is then planned from the new start, to the new optimum. (In an empty world
// the start-goal edge is found without informed samples, so this does not show that the sampler was remade; solve()
// remakes it whenever the start or goal states differ from the ones it was made for.)
TEST(BITstar2, StartMovedInPlaceAfterClearIsPlannedFrom)
{
    const problems::Problem problem = problems::makeEmptyWorld(2u); // start (0.1, 0.1), goal (0.9, 0.9)
    auto planner = test::makePlanner(problem);
    const ob::ProblemDefinitionPtr pdef = problem.pdef();
    ASSERT_EQ(
        PlannerStatus::StatusType(planner->solve(test::either(test::evaluationLimit(2000u), test::safetyCap(kCap)))),
        PlannerStatus::EXACT_SOLUTION);

    ob::ScopedState<> start(problem.space());
    start[0] = 0.9;
    start[1] = 0.1;
    pdef->clearStartStates();
    pdef->addStartState(start);
    pdef->clearSolutionPaths();
    planner->clear();
    ASSERT_EQ(
        PlannerStatus::StatusType(planner->solve(test::either(test::evaluationLimit(2000u), test::safetyCap(kCap)))),
        PlannerStatus::EXACT_SOLUTION);
    auto path = test::solutionPath(pdef);
    ASSERT_NE(path, nullptr);
    EXPECT_TRUE(test::isValidSolution(problem, *path, pdef));
    EXPECT_LT(problem.space()->distance(path->getState(0), start.get()), 1e-12);
    // The optimum is now the straight segment of length 0.8 (it was 0.8 sqrt 2).
    EXPECT_LT(path->length(), 0.8 * 1.01);
}

TEST(BITstar2, TwoHundredSolvesWithChangingProblemsKeepMemoryBounded)
{
    // One planner, 200 problem definitions with random start and goal on either side of a wall with a gap (always
    // solvable). Alternates clear() and clearQuery() between problems.
    const problems::Problem world = problems::makeWallGap(2u, 0.15);
    const ob::SpaceInformationPtr &si = world.si();
    auto planner = std::make_shared<test::Planner>(si);
    std::mt19937 gen(200u);
    std::uniform_real_distribution<double> left(0.02, 0.45);
    std::uniform_real_distribution<double> right(0.55, 0.98);
    std::uniform_real_distribution<double> any(0.02, 0.98);

    constexpr int kWarmUp = 20;
    constexpr int kSolves = 200;
    std::size_t rssAfterWarmUp = 0u;
    int exact = 0;
    for (int i = 0; i < kSolves; ++i)
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> start(si->getStateSpace());
        ob::ScopedState<> goal(si->getStateSpace());
        do
        {
            start[0] = left(gen);
            start[1] = any(gen);
        } while (!si->isValid(start.get()));
        do
        {
            goal[0] = right(gen);
            goal[1] = any(gen);
        } while (!si->isValid(goal.get()));
        if (i % 2 == 1)
            std::swap(start, goal);
        pdef->setStartAndGoalStates(start, goal);
        pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

        if (i % 2 == 0)
            planner->clear();
        else
            planner->clearQuery();
        planner->setProblemDefinition(pdef);
        // To the first solution, then on for a few batches (improvements, pruning) before the problem changes.
        PlannerStatus status = planner->solve(test::firstSolutionOrCap(pdef, kCap));
        if (PlannerStatus::StatusType(status) == PlannerStatus::EXACT_SOLUTION)
            status = planner->solve(test::either(test::evaluationLimit(400u), test::safetyCap(kCap)));
        if (PlannerStatus::StatusType(status) == PlannerStatus::EXACT_SOLUTION)
        {
            ++exact;
            auto path = test::solutionPath(pdef);
            ASSERT_NE(path, nullptr);
            ASSERT_TRUE(test::isValidSolution(world, *path, pdef)) << "solve " << i;
        }
        else
            ADD_FAILURE() << "solve " << i << ": " << status.asString();
        if (i + 1 == kWarmUp)
            rssAfterWarmUp = test::residentBytes();
    }
    EXPECT_EQ(exact, kSolves);

    const std::size_t rssAtEnd = test::residentBytes();
    const double growthMB = (static_cast<double>(rssAtEnd) - static_cast<double>(rssAfterWarmUp)) / (1024.0 * 1024.0);
    // Generous: a leak of a whole search per solve would show as hundreds of MB. AddressSanitizer keeps freed memory
    // in quarantine (256 MB by default), so it gets a higher bound; LeakSanitizer checks leaks there at exit.
#if defined(__SANITIZE_ADDRESS__)
    const double boundMB = 400.0;
#else
    const double boundMB = 40.0;
#endif
    RecordProperty("rss_growth_kb", static_cast<int>(growthMB * 1024.0));
    std::cout << "RSS growth over " << kSolves - kWarmUp << " solves after warm-up: " << growthMB << " MB\n";
    EXPECT_LT(growthMB, boundMB) << "RSS after warm-up " << rssAfterWarmUp / (1024 * 1024) << " MB, at end "
                                 << rssAtEnd / (1024 * 1024) << " MB";
}

TEST(BITstar2, StopsOnceTheSolutionCostsNoMoreThanTheHeuristicAllows)
{
    // An empty square: the straight edge from start to goal is optimal (no solution can cost less than the
    // heuristic from the start to the goal state), so solve() returns with it instead of sampling batch after batch
    // until the termination condition. With and without a goal threshold, for lengths with different rounding.
    for (const auto &[from, to, threshold] :
         {std::tuple<std::array<double, 2>, std::array<double, 2>, double>{{0.1, 0.1}, {0.9, 0.9}, 0.0},
          {{0.1, 0.2}, {0.85, 0.63}, 0.0},
          {{0.1, 0.2}, {0.85, 0.63}, 0.05}})
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2u);
        space->setBounds(0.0, 1.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        ob::ScopedState<> start(space), goal(space);
        start[0] = from[0];
        start[1] = from[1];
        goal[0] = to[0];
        goal[1] = to[1];
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        if (threshold > 0.0)
            pdef->setStartAndGoalStates(start, goal, threshold);
        else
            pdef->setStartAndGoalStates(start, goal);
        pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
        ompl::geometric::BITstar2 planner(si);
        planner.setProblemDefinition(pdef);
        planner.setup();
        ASSERT_EQ(planner.solve(test::safetyCap(kCap)), PlannerStatus::EXACT_SOLUTION);
        EXPECT_NEAR(test::solutionCost(pdef), std::hypot(to[0] - from[0], to[1] - from[1]), 1e-12);
        EXPECT_LE(test::progressDouble(planner, "batches INTEGER"), 2.0) << "threshold " << threshold;
    }
}
