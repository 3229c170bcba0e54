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

// OMPL's own contract for optimizing planners (the flow of OMPL's tests/geometric/2d/2dcircles_optimize.cpp, on
// circles and queries of our own), run on every optimizing planner of the benchmark registry: 2BIT* and its peers
// pass the same test, so a failure of 2BIT* here is 2BIT*'s.
//  - the planner is set up before its problem definition has a start or a goal;
//  - several queries on one planner object, with clear() and clearSolutionPaths() between them;
//  - with the cost threshold at infinity, solve() stops at the first solution;
//  - with an unreachable threshold, repeated short solve() calls are each solved, exact, never optimized, and
//    their costs never rise;
//  - with the threshold at the first cost, solve() returns an optimized solution;
//  - no cost is below the straight-line bound, and every path is valid at a resolution finer than the planner's.
// Short solves are bounded by counts of termination-condition evaluations (a clock is only a safety cap), except
// for multithreaded planners (OMPL's PRM family), whose evaluations come from two threads at rates unrelated to
// their work: they get a short time slice, as in OMPL's own test. The test asserts no time.
// Peers that fail the contract through a bug of their own in the linked OMPL are skipped with the reason (see
// knownPeerFailure()), so the output names them; 2BIT* and BIT* are never skipped.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <ompl/config.h>

#include "TestSupport.h"
#include "arcnav/benchmark/Planners.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ab = arcnav::benchmark;
using ob::PlannerStatus;

namespace
{
    constexpr double kCap = 20.0;                    // seconds, safety only
    constexpr std::size_t kShortSolves = 5u;         // short solve() calls after the first solution, per query
    constexpr std::size_t kShortEvaluations = 400u;  // termination-condition evaluations per short call
    constexpr std::size_t kLongEvaluations = 20000u; // ... for the call that must meet the threshold
    constexpr double kShortSlice = 0.1;              // seconds per short call of a multithreaded planner
    constexpr double kLongSlice = 1.0; // cap of the call that must meet the threshold (it may not improve)

    struct Circle
    {
        double x, y, r;
    };

    // A 10 m x 10 m square with circles of several sizes; every query but the last is blocked on the straight line.
    const std::vector<Circle> kCircles{{2.5, 2.5, 1.2}, {5.0, 5.0, 1.5}, {7.5, 2.0, 1.0}, {2.0, 7.5, 1.0},
                                       {7.8, 7.6, 1.3}, {5.0, 1.0, 0.6}, {1.0, 5.0, 0.6}, {5.2, 8.8, 0.7},
                                       {8.8, 5.0, 0.7}, {3.6, 4.4, 0.4}};

    struct Query
    {
        double sx, sy, gx, gy;
    };
    const std::vector<Query> kQueries{
        {0.5, 0.5, 9.5, 9.5}, {9.5, 0.5, 0.5, 9.5}, {2.5, 0.5, 7.5, 9.5}, {0.5, 3.0, 9.5, 6.5}, {6.2, 3.0, 9.5, 3.5}};

    // The planners see every circle grown by kMargin, more than a segment checked every 0.14 m can cut into the
    // smallest circle between two checks (0.14^2 / (8 * 0.4) = 6 mm); paths are then checked against the true circles.
    constexpr double kMargin = 0.02;

    bool isFree(double x, double y, double margin)
    {
        return std::none_of(kCircles.begin(), kCircles.end(),
                            [x, y, margin](const Circle &c) { return std::hypot(x - c.x, y - c.y) <= c.r + margin; });
    }

    double coordinate(const ob::State *state, unsigned int i)
    {
        return state->as<ob::RealVectorStateSpace::StateType>()->values[i];
    }

    ob::SpaceInformationPtr circlesSpace()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2u);
        space->setBounds(0.0, 10.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *state)
                                    { return isFree(coordinate(state, 0u), coordinate(state, 1u), kMargin); });
        // 1 % of the space's extent (14.1 m): motions are checked every 0.14 m.
        si->setStateValidityCheckingResolution(0.01);
        si->setup();
        return si;
    }

    // The path's segments at 2 cm, far finer than the planner's checks, against the true circles.
    ::testing::AssertionResult isFreePath(const ob::SpaceInformationPtr &si, const og::PathGeometric &path)
    {
        ob::State *between = si->allocState();
        for (std::size_t i = 0u; i + 1u < path.getStateCount(); ++i)
        {
            const ob::State *a = path.getState(i);
            const ob::State *b = path.getState(i + 1u);
            const auto steps = static_cast<std::size_t>(std::ceil(si->distance(a, b) / 0.02));
            for (std::size_t k = 0u; k <= steps; ++k)
            {
                si->getStateSpace()->interpolate(a, b, steps == 0u ? 0.0 : static_cast<double>(k) / steps, between);
                const double x = coordinate(between, 0u);
                const double y = coordinate(between, 1u);
                if (!isFree(x, y, 0.0))
                {
                    si->freeState(between);
                    return ::testing::AssertionFailure()
                           << "segment " << i << " enters a circle at (" << x << ", " << y << ")";
                }
            }
        }
        si->freeState(between);
        return ::testing::AssertionSuccess();
    }

    // True after n evaluations (atomic: some planners evaluate the condition from a second thread).
    ob::PlannerTerminationCondition evaluations(std::size_t n)
    {
        auto count = std::make_shared<std::atomic<std::size_t>>(0u);
        return ob::PlannerTerminationCondition([count, n] { return ++(*count) > n; });
    }

    // A short (or, for the threshold call, a longer) solve() budget for this planner.
    ob::PlannerTerminationCondition budget(const ob::Planner &planner, bool isLong)
    {
        if (planner.getSpecs().multithreaded)
            return ob::timedPlannerTerminationCondition((isLong ? kLongSlice : kShortSlice) * arcnav::test::slowdown());
        return arcnav::test::either(evaluations(isLong ? kLongEvaluations : kShortEvaluations),
                                    arcnav::test::safetyCap(isLong ? kLongSlice : kCap));
    }

    // Why a peer of the linked OMPL cannot pass this contract (empty when it should). Each was seen here, in this
    // test, with Debian's OMPL 1.5.2 or with OMPL 2.0.2 built from its release.
    std::string knownPeerFailure(const std::string &name)
    {
        if (name == "SPARS" || name == "SPARStwo")
            return "an asymptotically near-optimal roadmap spanner: it returns the spanner's path, whose cost rises "
                   "between short solves";
        if (name == "AITstar")
            return "crashes in solve() on a repeated query after clear() (AITstar::updateExactSolution() in 1.5.2, "
                   "segmentation fault in 2.0.2 too)";
        if (name == "AnytimePathShortening")
            return "without planners of its own, setup() makes them from the problem definition's goal "
                   "(SelfConfig::getDefaultPlanner): a segmentation fault when set up before the problem has one";
        if (name == "RRTXstatic")
            return "its cost rose between two short solves (10.3424 to 10.3427 on the third query, OMPL 1.5.2)";
        if (name == "RRTsharp")
            return "its cost rose between two short solves (13.1467 to 13.1481 and 11.1643 to 11.1821, OMPL 1.5.2)";
#if OMPL_VERSION_VALUE < 2000000
#ifdef __SANITIZE_ADDRESS__
        if (name == "LazyPRM" || name == "LazyPRMstar")
            return "OMPL 1.5.2: leaks states it allocates (LeakSanitizer fails the test: 4,068 and 33,508 "
                   "allocations); the Release suite runs it";
#endif
        if (name == "InformedRRTstar" || name == "SORRTstar")
            return "OMPL 1.5.2: crashes in solve() when set up before the problem has a start state";
#else
        if (name == "SORRTstar")
            return "OMPL 2.0.2: OrderedInfSampler::sampleUniform() runs for minutes without looking at the "
                   "termination condition (seen in clearBatch())";
        if (name == "BLITstar")
            return "OMPL 2.0.2: crashes in BLITstar::isValidAtResolution() (blitstar::Vertex::isWhitelistedAsChild) "
                   "on a repeated query after clear()";
#endif
        return "";
    }

    double pathCost(const ob::ProblemDefinitionPtr &pdef)
    {
        return pdef->getSolutionPath()->cost(pdef->getOptimizationObjective()).value();
    }

    // The registry's planners that say they optimize paths.
    std::vector<std::string> optimizingPlanners()
    {
        const ob::SpaceInformationPtr si = circlesSpace();
        std::vector<std::string> names;
        for (const auto &name : ab::availablePlanners())
            if (ab::makePlanner(name, si)->getSpecs().optimizingPaths)
                names.push_back(name);
        return names;
    }

    class OptimizingPlanner : public ::testing::TestWithParam<std::string>
    {
    };
} // namespace

TEST(OptimizingPlanners, TheRegistryHasTwoBITstarVariantsAndBITstarNoneOfThemSkipped)
{
    const std::vector<std::string> names = optimizingPlanners();
    for (const char *expected : {"BITstar2-mixed", "BITstar2-adaptive", "BITstar"})
    {
        EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
        EXPECT_EQ(knownPeerFailure(expected), "");
    }
}

TEST_P(OptimizingPlanner, SetUpBeforeItsProblemThenSeveralQueries)
{
    if (const std::string failure = knownPeerFailure(GetParam()); !failure.empty())
        GTEST_SKIP() << GetParam() << ": " << failure;
    const ob::SpaceInformationPtr si = circlesSpace();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    auto opt = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    opt->setCostThreshold(opt->infiniteCost());
    pdef->setOptimizationObjective(opt);

    const ob::PlannerPtr planner = ab::makePlanner(GetParam(), si);
    planner->setProblemDefinition(pdef);
    ASSERT_NO_THROW(planner->setup()) << "set up while the problem has no start and no goal";

    ob::ScopedState<> start(si), goal(si);
    for (std::size_t q = 0u; q < kQueries.size(); ++q)
    {
        SCOPED_TRACE("query " + std::to_string(q));
        start[0] = kQueries[q].sx;
        start[1] = kQueries[q].sy;
        goal[0] = kQueries[q].gx;
        goal[1] = kQueries[q].gy;
        ASSERT_TRUE(si->isValid(start.get()) && si->isValid(goal.get()));
        pdef->setStartAndGoalStates(start, goal);
        planner->clear();
        pdef->clearSolutionPaths();
        const double straight = si->distance(start.get(), goal.get());

        // Threshold at infinity: solved at the first solution.
        opt->setCostThreshold(opt->infiniteCost());
        PlannerStatus status = planner->solve(arcnav::test::safetyCap(kCap));
        ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();
        ASSERT_TRUE(pdef->hasExactSolution());
        const double first = pathCost(pdef);
        auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
        ASSERT_NE(path, nullptr);
        EXPECT_TRUE(isFreePath(si, *path));
        EXPECT_LT(si->distance(path->getState(0u), start.get()), 1e-9);
        EXPECT_TRUE(pdef->getGoal()->isSatisfied(path->getStates().back()));

        // An unreachable threshold: every short call is solved, exact, not optimized, and never worse.
        opt->setCostThreshold(ob::Cost(std::numeric_limits<double>::epsilon()));
        double previous = first;
        for (std::size_t call = 0u; call < kShortSolves; ++call)
        {
            SCOPED_TRACE("short solve " + std::to_string(call));
            pdef->clearSolutionPaths();
            status = planner->solve(budget(*planner, false));
            ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();
            ASSERT_TRUE(pdef->hasExactSolution());
            EXPECT_FALSE(pdef->hasApproximateSolution());
            EXPECT_FALSE(pdef->hasOptimizedSolution()) << "optimized while the threshold is unreachable";
            const double cost = pathCost(pdef);
            EXPECT_LE(cost, previous * (1.0 + 1e-12)) << "the cost rose";
            EXPECT_GE(cost, straight * (1.0 - 1e-9)) << "below the straight-line bound";
            previous = cost;
        }
        path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
        ASSERT_NE(path, nullptr);
        EXPECT_TRUE(isFreePath(si, *path));

        // The threshold at the first cost: met, and the solution says so. (OMPL's isSatisfied() is strict: a
        // solution that still costs exactly the first cost, the straight line of the last query, is not optimized.)
        opt->setCostThreshold(ob::Cost(first));
        pdef->clearSolutionPaths();
        status = planner->solve(budget(*planner, true));
        ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();
        EXPECT_TRUE(pdef->hasOptimizedSolution() || opt->isCostEquivalentTo(ob::Cost(pathCost(pdef)), ob::Cost(first)))
            << "cost " << pathCost(pdef) << ", threshold " << first;
        EXPECT_LE(pathCost(pdef), first * (1.0 + 1e-12));
        EXPECT_GE(pathCost(pdef), straight * (1.0 - 1e-9));
    }
}

INSTANTIATE_TEST_SUITE_P(Registry, OptimizingPlanner, ::testing::ValuesIn(optimizingPlanners()),
                         [](const ::testing::TestParamInfo<std::string> &info)
                         {
                             std::string name = info.param;
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });
