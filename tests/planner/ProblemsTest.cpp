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

// The abstract problems the planner tests rely on: reproducible worlds, free starts and goals, the analytic optimum,
// the grid-map parser and the ground-truth segment check.
#include <cmath>
#include <stdexcept>

#include <ompl/base/ScopedState.h>

#include "TestSupport.h"

using namespace arcnav;
namespace ob = ompl::base;

namespace
{
    bool sameBoxes(const problems::Problem &a, const problems::Problem &b)
    {
        const auto &x = a.world->boxes();
        const auto &y = b.world->boxes();
        if (x.size() != y.size())
            return false;
        for (std::size_t i = 0; i < x.size(); ++i)
        {
            if (x[i].lower != y[i].lower || x[i].upper != y[i].upper)
                return false;
        }
        return true;
    }
} // namespace

TEST(AbstractProblems, RandomBoxWorldIsReproducibleFromItsSeed)
{
    for (unsigned int n : {2u, 4u, 8u})
    {
        const problems::Problem a = problems::makeRandomBoxWorld(n, 5u);
        const problems::Problem b = problems::makeRandomBoxWorld(n, 5u);
        const problems::Problem c = problems::makeRandomBoxWorld(n, 6u);
        EXPECT_FALSE(a.world->boxes().empty()) << "R^" << n;
        EXPECT_TRUE(sameBoxes(a, b)) << "R^" << n;
        EXPECT_FALSE(sameBoxes(a, c)) << "R^" << n;
    }
}

TEST(AbstractProblems, StartsAndGoalsAreFreeInEveryProblem)
{
    // The constructors throw if a start or the goal is invalid; this also covers every kind once.
    EXPECT_NO_THROW(problems::makeGridMap(problems::defaultGridMapRows()));
    EXPECT_NO_THROW(problems::makeWallGap(4u));
    EXPECT_NO_THROW(problems::makeClosedWall(2u));
    EXPECT_NO_THROW(problems::makeEmptyWorld(3u));
    EXPECT_NO_THROW(problems::makeCornerWorld());
    EXPECT_NO_THROW(problems::makeSE2BoxWorld(1u));
    EXPECT_NO_THROW(problems::makeSE3BoxWorld(1u));
    EXPECT_NO_THROW(problems::makeDubinsBoxWorld(1u));
    for (std::uint32_t seed = 1u; seed <= 20u; ++seed)
        EXPECT_NO_THROW(problems::makeRandomBoxWorld(8u, seed)) << seed;
}

TEST(AbstractProblems, CornerWorldOptimumGoesAroundTheCorner)
{
    const problems::Problem p = problems::makeCornerWorld();
    const double straight = 0.6 * std::sqrt(2.0);
    EXPECT_GT(p.trueOptimalCost, straight);
    EXPECT_NEAR(p.trueOptimalCost, 2.0 * std::sqrt(0.2), 1e-12);
    EXPECT_GT(p.optimalCost, p.trueOptimalCost);
    EXPECT_LT(p.optimalCost, p.trueOptimalCost + 4.0 * p.margin);

    // The straight line collides, the two segments through the (inflated) corner are free for the planner.
    const ob::State *s = p.pdef()->getStartState(0);
    ob::ScopedState<> g(p.space());
    g[0] = 0.8;
    g[1] = 0.8;
    ob::ScopedState<> c(p.space());
    c[0] = 0.4 - 1.01 * p.margin;
    c[1] = 0.6 + 1.01 * p.margin;
    EXPECT_FALSE(p.si()->checkMotion(s, g.get()));
    EXPECT_TRUE(p.si()->checkMotion(s, c.get()));
    EXPECT_TRUE(p.si()->checkMotion(c.get(), g.get()));
    EXPECT_TRUE(p.validSegment(s, c.get(), 1e-4));
}

TEST(AbstractProblems, GroundTruthFindsCollisionsBetweenFreeEndpoints)
{
    const problems::Problem p = problems::makeClosedWall(2u);
    ob::ScopedState<> a(p.space());
    ob::ScopedState<> b(p.space());
    a[0] = 0.3;
    a[1] = 0.5;
    b[0] = 0.7;
    b[1] = 0.5;
    EXPECT_TRUE(p.validState(a.get()));
    EXPECT_TRUE(p.validState(b.get()));
    EXPECT_FALSE(p.validSegment(a.get(), b.get(), 0.01));
    // A step longer than the wall jumps over it: the check is only as good as its resolution.
    EXPECT_TRUE(p.validSegment(a.get(), b.get(), 1.0));
}

TEST(AbstractProblems, GridMapParserRejectsMalformedMaps)
{
    EXPECT_THROW(problems::makeGridMap({"#S.G#", "#..#"}), std::invalid_argument);  // ragged
    EXPECT_THROW(problems::makeGridMap({"#S..#", "#...#"}), std::invalid_argument); // no goal
    EXPECT_THROW(problems::makeGridMap({"#SxG#"}), std::invalid_argument);          // bad character
    EXPECT_THROW(problems::makeGridMap({"#SSG#"}), std::invalid_argument);          // two starts
    const problems::Problem p = problems::makeGridMap(problems::defaultGridMapRows());
    EXPECT_EQ(p.world->dimension(), 2u);
    EXPECT_FALSE(p.world->boxes().empty());
}
