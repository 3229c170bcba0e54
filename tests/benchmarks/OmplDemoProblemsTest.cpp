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

// The problems after OMPL's demo benchmarks (kinematic chain in a horn, hypercube corridor): they build from a
// problem set, start and goal are valid, a known-valid path passes and a path through an obstacle fails both the
// planner's checker and the ground truth, bad options are refused naming the key, and the runner's 4x
// re-validation runs on them.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>

#include "arcnav/benchmark/Config.h"
#include "arcnav/benchmark/ProblemFactory.h"
#include "arcnav/benchmark/Runner.h"
#include "arcnav/problems/OmplDemoProblems.h"

namespace ab = arcnav::benchmark;
namespace ap = arcnav::problems;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    const char *kSet = R"(name: demos
planners: [RRTConnect]
problems:
  - {name: chain10, kind: kinematic_chain, links: 10}
  - {name: chain20, kind: kinematic_chain, links: 20, gap: 0.12, wall_segments: 15}
  - {name: chain2, kind: kinematic_chain, links: 2}
  - {name: cube6, kind: hypercube_corridor, dimension: 6}
  - {name: cube2, kind: hypercube_corridor, dimension: 2, width: 0.05}
  - {name: cube30, kind: hypercube_corridor, dimension: 30}
)";

    std::string errorOf(const std::string &text)
    {
        try
        {
            const ab::ProblemSet set = ab::parseProblemSet(text, "cfg.yaml", ".");
            for (const auto &spec : set.problems)
                ab::makeProblem(spec);
        }
        catch (const arcnav::Error &e)
        {
            return e.what();
        }
        return "";
    }

    // A chain stretched straight out with its first link at `angle`.
    ob::ScopedState<> stretched(const ap::Problem &p, double angle)
    {
        ob::ScopedState<> s(p.space());
        for (unsigned int i = 0; i < p.space()->getDimension(); ++i)
            s[i] = i == 0u ? angle : 0.0;
        return s;
    }

    og::PathGeometric pathOf(const ap::Problem &p, const std::vector<ob::ScopedState<>> &states)
    {
        og::PathGeometric path(p.si());
        for (const auto &s : states)
            path.append(s.get());
        return path;
    }

    bool checkedValid(const ap::Problem &p, const og::PathGeometric &path)
    {
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            if (!p.si()->isValid(path.getState(i)) ||
                (i + 1u < path.getStateCount() && !p.si()->checkMotion(path.getState(i), path.getState(i + 1u))))
                return false;
        return true;
    }
} // namespace

TEST(OmplDemoProblems, EveryInstanceBuildsWithValidStartAndGoal)
{
    const ab::ProblemSet set = ab::parseProblemSet(kSet, "cfg.yaml", ".");
    ASSERT_EQ(set.problems.size(), 6u);
    for (const auto &spec : set.problems)
    {
        const ap::Problem p = ab::makeProblem(spec);
        EXPECT_EQ(p.name, spec.name);
        ASSERT_TRUE(p.hasGroundTruth()) << spec.name;
        const ob::State *goal = p.pdef()->getGoal()->as<ob::GoalState>()->getState();
        EXPECT_TRUE(p.si()->isValid(p.pdef()->getStartState(0))) << spec.name;
        EXPECT_TRUE(p.si()->isValid(goal)) << spec.name;
        EXPECT_TRUE(p.validState(p.pdef()->getStartState(0))) << spec.name;
        EXPECT_TRUE(p.validState(goal)) << spec.name;
        // The straight line from start to goal is blocked: these are narrow-passage problems.
        EXPECT_FALSE(p.si()->checkMotion(p.pdef()->getStartState(0), goal)) << spec.name;
    }
    EXPECT_EQ(ab::makeProblem(set.problems[1]).space()->getDimension(), 20u);
    EXPECT_EQ(ab::makeProblem(set.problems[5]).space()->getDimension(), 30u);
}

TEST(OmplDemoProblems, ChainSpaceMetricAndWrapping)
{
    const auto chain = std::make_shared<ap::KinematicChainSpace>(4u);
    const ap::KinematicChainSpace &space = *chain;
    ob::ScopedState<> a(chain);
    ob::ScopedState<> b(chain);
    for (unsigned int i = 0; i < 4u; ++i)
    {
        a[i] = 0.0;
        b[i] = 0.0;
    }
    b[0] = kPi; // the same straight chain pointing the other way: joint i (at i / 4) moves 2 i / 4
    EXPECT_NEAR(space.distance(a.get(), b.get()), 2.0 * (1 + 2 + 3 + 4) / 4.0, 1e-12);
    EXPECT_NEAR(space.getMaximumExtent(), 5.0, 1e-12);
    // The short way round: from 3 to -3 through pi, not through 0.
    a[0] = 3.0;
    b[0] = -3.0;
    ob::ScopedState<> mid(chain);
    space.interpolate(a.get(), b.get(), 0.5, mid.get());
    EXPECT_NEAR(std::abs(mid[0]), kPi, 1e-9);
    mid[0] = 3.0 * kPi;
    space.enforceBounds(mid.get());
    EXPECT_NEAR(std::abs(mid[0]), kPi, 1e-9);
    EXPECT_TRUE(space.satisfiesBounds(mid.get()));
}

TEST(OmplDemoProblems, ChainKnownPathPassesAndAPathThroughTheWallFails)
{
    ap::KinematicChainOptions options;
    options.links = 10u;
    const ap::Problem p = ap::makeKinematicChain(options);
    // Valid: the stretched start swings down through the lower half-plane (across the +-pi wrap), where there
    // is no wall.
    const auto start = stretched(p, kPi - 0.001);
    const auto down = stretched(p, -kPi / 2.0);
    const og::PathGeometric valid = pathOf(p, {start, stretched(p, -3.0), down});
    EXPECT_TRUE(checkedValid(p, valid));
    std::string why;
    EXPECT_TRUE(p.validPath(valid, p.checkStep() / 4.0, &why)) << why;
    // Through the outer wall: the stretched chain pointing along +x crosses it.
    const auto right = stretched(p, 0.0);
    EXPECT_FALSE(p.si()->isValid(right.get()));
    EXPECT_FALSE(p.validState(right.get()));
    const og::PathGeometric blocked = pathOf(p, {down, right, stretched(p, kPi / 2.0)});
    EXPECT_FALSE(checkedValid(p, blocked));
    EXPECT_FALSE(p.validPath(blocked, p.checkStep() / 4.0));
    // The channel: every wall segment runs at the gap from its link of the folded goal.
    const double gap = std::log(10.0) / 10.0;
    for (const auto &wall : ap::kinematicChainWalls(options))
    {
        const double mid[2] = {0.5 * (wall.a[0] + wall.b[0]), 0.5 * (wall.a[1] + wall.b[1])};
        EXPECT_GT(std::hypot(mid[0], mid[1]), 0.0);
        EXPECT_GE(ap::segmentDistance(wall, ap::PlaneSegment{{0.0, 0.0}, {0.1, 0.0}}), gap * 0.9);
    }
    EXPECT_EQ(ap::kinematicChainWalls(options).size(), 18u);
}

TEST(OmplDemoProblems, SegmentDistance)
{
    const ap::PlaneSegment s{{0.0, 0.0}, {1.0, 0.0}};
    EXPECT_DOUBLE_EQ(ap::segmentDistance(s, ap::PlaneSegment{{0.5, -1.0}, {0.5, 1.0}}), 0.0);
    EXPECT_DOUBLE_EQ(ap::segmentDistance(s, ap::PlaneSegment{{2.0, 1.0}, {3.0, 1.0}}), std::sqrt(2.0));
    EXPECT_DOUBLE_EQ(ap::segmentDistance(s, ap::PlaneSegment{{0.5, 0.25}, {0.5, 1.0}}), 0.25);
}

TEST(OmplDemoProblems, CorridorKnownPathPassesAndTheDiagonalFails)
{
    const unsigned int n = 6u;
    const ap::Problem p = ap::makeHypercubeCorridor(n, 0.1);
    // Valid: along the edges, one coordinate after the other from 0 to 1.
    std::vector<ob::ScopedState<>> corners;
    ob::ScopedState<> c(p.space());
    for (unsigned int i = 0; i < n; ++i)
        c[i] = 0.0;
    corners.push_back(c);
    for (unsigned int i = 0; i < n; ++i)
    {
        c[i] = 1.0;
        corners.push_back(c);
    }
    const og::PathGeometric edges = pathOf(p, corners);
    EXPECT_TRUE(checkedValid(p, edges));
    std::string why;
    EXPECT_TRUE(p.validPath(edges, p.checkStep() / 4.0, &why)) << why;
    EXPECT_NEAR(edges.length(), static_cast<double>(n), 1e-12);
    // Invalid: the diagonal, and a short cut across one face.
    const og::PathGeometric diagonal = pathOf(p, {corners.front(), corners.back()});
    EXPECT_FALSE(checkedValid(p, diagonal));
    EXPECT_FALSE(p.validPath(diagonal, p.checkStep() / 4.0));
    const og::PathGeometric face = pathOf(p, {corners[0], corners[2]});
    EXPECT_FALSE(p.si()->checkMotion(face.getState(0), face.getState(1)));
    EXPECT_FALSE(p.validPath(face, p.checkStep() / 4.0));
    // The second edge before the first is outside the tube.
    ob::ScopedState<> wrongOrder(p.space());
    for (unsigned int i = 0; i < n; ++i)
        wrongOrder[i] = i == 1u ? 0.5 : 0.0;
    EXPECT_FALSE(p.si()->isValid(wrongOrder.get()));
    EXPECT_FALSE(p.validState(wrongOrder.get()));
    // The runner's re-validation at 4x the resolution runs on the problem's own checker.
    EXPECT_TRUE(ab::validAtFinerResolution(edges, 4u));
    EXPECT_FALSE(ab::validAtFinerResolution(diagonal, 4u));
}

TEST(OmplDemoProblems, RunnerRevalidatesAChainPath)
{
    ap::KinematicChainOptions options;
    options.links = 20u;
    const ap::Problem p = ap::makeKinematicChain(options);
    const og::PathGeometric valid =
        pathOf(p, {stretched(p, kPi - 0.001), stretched(p, -3.0), stretched(p, -kPi / 2.0)});
    EXPECT_TRUE(ab::validAtFinerResolution(valid, 4u));
    const og::PathGeometric blocked = pathOf(p, {stretched(p, -kPi / 2.0), stretched(p, 0.0)});
    EXPECT_FALSE(ab::validAtFinerResolution(blocked, 4u));
}

TEST(OmplDemoProblems, BadOptionsAreRefusedNamingTheKey)
{
    auto problem = [](const std::string &fields)
    { return "name: x\nplanners: [RRTConnect]\nproblems:\n  - {name: p, " + fields + "}\n"; };
    const std::string e1 = errorOf(problem("kind: kinematic_chain, links: 1"));
    EXPECT_NE(e1.find("problems[0].links: expected an integer in [2, 1000], got '1'"), std::string::npos) << e1;
    const std::string e2 = errorOf(problem("kind: kinematic_chain"));
    EXPECT_NE(e2.find("problems[0].links: missing"), std::string::npos) << e2;
    const std::string e3 = errorOf(problem("kind: kinematic_chain, links: 10, gap: -0.1"));
    EXPECT_NE(e3.find("problems[0].gap: expected a number in (0, 0.5]"), std::string::npos) << e3;
    const std::string e4 = errorOf(problem("kind: kinematic_chain, links: 10, wall_segments: 10"));
    EXPECT_NE(e4.find("problems[0].wall_segments: expected an integer in [1, 9], got '10'"), std::string::npos) << e4;
    const std::string e5 = errorOf(problem("kind: kinematic_chain, links: 10, gap: 0.001"));
    EXPECT_NE(e5.find("gap 0.001"), std::string::npos) << e5;
    EXPECT_NE(e5.find("margin"), std::string::npos) << e5;
    const std::string e6 = errorOf(problem("kind: hypercube_corridor, dimension: 6, width: 0.5"));
    EXPECT_NE(e6.find("problems[0].width: expected a half-width below 0.5"), std::string::npos) << e6;
    const std::string e7 = errorOf(problem("kind: hypercube_corridor, dimension: 1"));
    EXPECT_NE(e7.find("problems[0].dimension: expected an integer in [2, 1000], got '1'"), std::string::npos) << e7;
    const std::string e8 = errorOf(problem("kind: hypercube_corridor, dimension: 6, links: 3"));
    EXPECT_NE(e8.find("problems[0].links: unknown key for kind 'hypercube_corridor'"), std::string::npos) << e8;
    const std::string e9 = errorOf(problem("kind: hypercube_corridor, dimension: 6, width: 0.0001"));
    EXPECT_NE(e9.find("width must be in"), std::string::npos) << e9;
}

TEST(OmplDemoProblems, TheKindsAreListed)
{
    const auto &kinds = ab::problemKinds();
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), "kinematic_chain"), kinds.end());
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), "hypercube_corridor"), kinds.end());
}
