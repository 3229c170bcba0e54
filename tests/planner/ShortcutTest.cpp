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
#include <utility>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/bitstar2/datastructures/PathShortcut.h>

#include "ScriptedSampler.h"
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

namespace
{
    // A wall at x in [0.5 - w / 2, 0.5 + w / 2], y in [0.2, 0.8], thinner than the validator's step: a straight motion
    // across it may fall between the states a discrete check looks at.
    constexpr double kWallStep = 0.02 * 1.4142135623730951; // the unit square's checking step at resolution 0.02
    constexpr double kWallWidth = 0.6 * kWallStep;
    bool inThinWall(double x, double y)
    {
        return std::abs(x - 0.5) <= 0.5 * kWallWidth && y >= 0.2 && y <= 0.8;
    }

    // Whether some segment of the path meets the wall's body, two steps away from its ends, looked at every 1e-5.
    // A segment that clips a corner of the wall may cross it by less than any resolution; one through the body
    // runs at least the wall's width inside it.
    bool inThinWallsBody(double x, double y)
    {
        return inThinWall(x, y) && y >= 0.2 + 2.0 * kWallStep && y <= 0.8 - 2.0 * kWallStep;
    }
    bool crossesThinWall(const og::PathGeometric &path)
    {
        for (std::size_t i = 0u; i + 1u < path.getStateCount(); ++i)
        {
            const auto *a = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
            const auto *b = path.getState(i + 1u)->as<ob::RealVectorStateSpace::StateType>()->values;
            const auto steps = static_cast<int>(std::hypot(b[0] - a[0], b[1] - a[1]) / 1e-5) + 1;
            for (int k = 0; k <= steps; ++k)
            {
                const double t = static_cast<double>(k) / steps;
                if (inThinWallsBody(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
                    return true;
            }
        }
        return false;
    }

    // The motion validator of a space whose validity checker knows the block [0.4, 0.6]^2: it looks at the segment
    // itself (every 1e-4, without the validity checker), as an exact or continuous validator would.
    class OwnBlockValidator : public ob::MotionValidator
    {
    public:
        using ob::MotionValidator::MotionValidator;
        bool checkMotion(const ob::State *s1, const ob::State *s2) const override
        {
            const auto *a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
            const auto *b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
            const auto steps = static_cast<int>(std::hypot(b[0] - a[0], b[1] - a[1]) / 1e-4) + 1;
            for (int k = 1; k <= steps; ++k)
            {
                const double t = static_cast<double>(k) / steps;
                const double x = a[0] + t * (b[0] - a[0]);
                const double y = a[1] + t * (b[1] - a[1]);
                if (x >= 0.4 && x <= 0.6 && y >= 0.4 && y <= 0.6)
                    return false;
            }
            return true;
        }
        bool checkMotion(const ob::State *s1, const ob::State *s2,
                         std::pair<ob::State *, double> & /*lastValid*/) const override
        {
            return checkMotion(s1, s2);
        }
    };
} // namespace

TEST(BITstar2Shortcut, AShortcutThatCrossesAWallBetweenTheValidatorsStatesIsRefused)
{
    // The wall is 0.6 of the validator's step wide: a shortcut across it passes the validator's own check about
    // four times in ten, and never one at four times its resolution. Every shortcut between the first and the last
    // segment of the path over the wall crosses it.
    const ob::SpaceInformationPtr si = test::unitSquare([](double x, double y) { return !inThinWall(x, y); }, 0.02);
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    ompl::RNG rng(11u);
    int shortened = 0;
    for (int trial = 0; trial < 50; ++trial)
    {
        og::PathGeometric path = pathThrough(si, {{0.1, 0.5}, {0.1, 0.9}, {0.9, 0.9}, {0.9, 0.5}});
        ASSERT_FALSE(crossesThinWall(path));
        const double before = path.length();
        og::bitstar2::shortcutPath(path, objective, 100u, rng, ob::plannerNonTerminatingCondition());
        EXPECT_FALSE(crossesThinWall(path)) << "trial " << trial;
        shortened += path.length() < before - 1e-9 ? 1 : 0;
    }
    EXPECT_GE(shortened, 40) << "shortcuts over the wall's top shorten the path";
}

TEST(BITstar2Shortcut, TheFinerCheckIsTheMotionValidators)
{
    // With a motion validator of its own, shortening asks the validity checker for a few states per attempt (the
    // shortcut's ends and the first state of each of the three shifted copies of its motion and of the two pieces
    // that stay): the finer check goes through the validator, as fast as it checks any motion.
    std::size_t stateChecks = 0u;
    const ob::SpaceInformationPtr si = test::unitSquare(
        [&stateChecks](double x, double y)
        {
            ++stateChecks;
            return !(x >= 0.4 && x <= 0.6 && y >= 0.4 && y <= 0.6);
        },
        0.002);
    si->setMotionValidator(std::make_shared<OwnBlockValidator>(si));
    si->setup();
    stateChecks = 0u;
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    ompl::RNG rng(7u);
    og::PathGeometric path =
        pathThrough(si, {{0.1, 0.5}, {0.2, 0.9}, {0.3, 0.65}, {0.5, 0.95}, {0.7, 0.65}, {0.8, 0.9}, {0.9, 0.5}});
    const double before = path.length();
    const unsigned int attempts = 200u;
    og::bitstar2::shortcutPath(path, objective, attempts, rng, ob::plannerNonTerminatingCondition());
    EXPECT_LT(path.length(), 0.8 * before);
    EXPECT_TRUE(everySegmentValid(path));
    EXPECT_LE(stateChecks, attempts * (2u + 3u * 3u));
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

TEST(BITstar2Shortcut, TheFirstSolutionsShorteningIsPublishedAsItGoes)
{
    // One solve() per query, on until the iteration after the first solution's: the first report is the graph's
    // path, then the shortened paths after 1, 2, 4, ... of the 100 attempts, each reported when it is shorter.
    // Published once at the end (as later solutions are), a query would report at most two costs.
    const ob::SpaceInformationPtr si = blockSpace();
    int reportedAsItGoes = 0;
    for (int query = 0; query < 10; ++query)
    {
        SCOPED_TRACE("query " + std::to_string(query));
        const ob::ProblemDefinitionPtr pdef =
            test::squareProblem(si, {0.1, 0.5}, {0.9, 0.5}, std::make_shared<ob::PathLengthOptimizationObjective>(si));
        auto planner = std::make_shared<test::Planner>(si);
        std::vector<double> reported;
        double firstIteration = -1.0;
        pdef->setIntermediateSolutionCallback(
            [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost &cost)
            {
                if (reported.empty())
                    firstIteration = test::progressDouble(*planner, "iterations INTEGER");
                reported.push_back(cost.value());
            });
        planner->setProblemDefinition(pdef);
        const ob::PlannerTerminationCondition afterTheFirst(
            [&] { return !reported.empty() && test::progressDouble(*planner, "iterations INTEGER") > firstIteration; });
        ASSERT_EQ(planner->solve(
                      ob::plannerOrTerminationCondition(afterTheFirst, ob::timedPlannerTerminationCondition(kCap))),
                  ob::PlannerStatus::EXACT_SOLUTION);
        ASSERT_FALSE(reported.empty());
        for (std::size_t i = 1u; i < reported.size(); ++i)
            EXPECT_LT(reported[i], reported[i - 1u]);
        EXPECT_NEAR(reported.back(), test::solutionCost(pdef), 1e-9);
        EXPECT_TRUE(everySegmentValid(*pdef->getSolutionPath()->as<og::PathGeometric>()));
        reportedAsItGoes += reported.size() >= 3u ? 1 : 0;
    }
    EXPECT_GE(reportedAsItGoes, 5) << "most first paths bend more than once and are shortened in several steps";
}

namespace
{
    // Two routes through a wall (x in [0.35, 0.65]) from (0.1, 0.5) to (0.9, 0.5): route A over the top, through a
    // gap at y in (0.96, 1]; route B through a channel at y in (0.56, 0.60), behind two fences
    // (x in [0.2, 0.3] and [0.7, 0.8], y in [0.45, 0.7]) that a path through B's samples passes below. B is the
    // shorter route, but the graph's path through its samples zig-zags and costs more than A's path shortened.
    bool inTwoRoutesObstacle(double x, double y)
    {
        const bool wall = x >= 0.35 && x <= 0.65 && !(y > 0.56 && y < 0.60) && !(y > 0.96);
        const bool fences = ((x >= 0.2 && x <= 0.3) || (x >= 0.7 && x <= 0.8)) && y >= 0.45 && y <= 0.7;
        return wall || fences;
    }

    double lengthThrough(const std::vector<std::array<double, 2>> &points)
    {
        double length = 0.0;
        for (std::size_t i = 0u; i + 1u < points.size(); ++i)
            length += std::hypot(points[i + 1u][0] - points[i][0], points[i + 1u][1] - points[i][1]);
        return length;
    }
} // namespace

TEST(BITstar2Shortcut, AGraphSolutionCostlierThanTheShortenedPathIsStillFoundAndShortenedBelowIt)
{
    // The first batch brings route A's samples (and states in the wall): the graph's path over the top, shortened.
    // The second brings route B's: the graph's path through them costs more than A's shortened path, less than A's
    // graph path; shortened, it costs less than any path over the top. The search is bounded by the graph's own
    // solution, the samples by the shortened path, so B's graph path is found, shortened, and published.
    const ob::SpaceInformationPtr si =
        test::unitSquare([](double x, double y) { return !inTwoRoutesObstacle(x, y); }, 0.002);
    const std::array<double, 2> start{0.1, 0.5};
    const std::array<double, 2> goal{0.9, 0.5};
    const std::array<double, 2> a1{0.15, 0.98}, a2{0.85, 0.98};
    const std::array<double, 2> b1{0.32, 0.25}, b2{0.34, 0.58}, b3{0.66, 0.58}, b4{0.68, 0.25};
    const double graphA = lengthThrough({start, a1, a2, goal});
    const double graphB = lengthThrough({start, b1, b2, b3, b4, goal});
    // The shortest path over the top: round the fences' upper inner corners into the gap's lower edge.
    const double optimumA = lengthThrough({start, {0.2, 0.7}, {0.35, 0.96}, {0.65, 0.96}, {0.8, 0.7}, goal});
    ASSERT_LT(optimumA, graphB);
    ASSERT_LT(graphB, graphA);

    auto script = std::make_shared<test::Script>();
    script->samples = {a1, a2};
    while (script->samples.size() < 10u) // the rest of the first batch of 10, in the wall
        script->samples.push_back({0.5, 0.05 + 0.05 * static_cast<double>(script->samples.size())});
    for (const auto &b : {b1, b2, b3, b4})
        script->samples.push_back(b);

    const ob::ProblemDefinitionPtr pdef =
        test::squareProblem(si, start, goal, std::make_shared<test::ScriptedObjective>(si, script));
    std::vector<double> reported;
    pdef->setIntermediateSolutionCallback([&reported](const ob::Planner *, const std::vector<const ob::State *> &,
                                                      const ob::Cost &cost) { reported.push_back(cost.value()); });
    auto planner = std::make_shared<test::Planner>(si);
    planner->setProblemDefinition(pdef);
    planner->setRewireFactor(20.0); // every pair of states is a neighbour
    planner->setStuckTreeDrawsPerBatch(0u);
    planner->setRootDraws(0u);            // the graph holds the script's states only
    planner->setSolutionShortcuts(1000u); // each route's path shortened close to its optimum
    auto dryBatch = std::make_shared<std::size_t>(0u);
    ASSERT_EQ(planner->solve(test::either(test::twoBatchesAfterTheScriptRanDry(*planner, script, dryBatch),
                                          test::safetyCap(kCap))),
              ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_NE(*dryBatch, 0u) << "stopped by the safety cap";

    // A's graph path first, then A's path as its shortening goes, down to below B's graph path, then B's shortened.
    std::vector<double> overTheTop;
    for (const double cost : reported)
        if (cost >= optimumA - 1e-4)
            overTheTop.push_back(cost);
    ASSERT_GE(overTheTop.size(), 2u);
    ASSERT_GT(reported.size(), overTheTop.size());
    EXPECT_NEAR(overTheTop.front(), graphA, 1e-9);
    EXPECT_LT(overTheTop.back(), graphB);
    const double published = test::solutionCost(pdef);
    EXPECT_LT(published, optimumA) << "the published path still goes over the top";
    EXPECT_TRUE(everySegmentValid(*pdef->getSolutionPath()->as<og::PathGeometric>()));
    EXPECT_NEAR(planner->bestCost().value(), published, 1e-9);
}
