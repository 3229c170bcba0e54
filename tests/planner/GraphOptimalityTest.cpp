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

// The search behind 2BIT*'s asymptotic optimality: once the samples stop coming, the planner's solution is the
// shortest path through its own states. The samples come from a scripted informed sampler (seeded, uniform, the
// objective hands it to the planner), so the test knows every sample and computes that shortest path itself, with
// Dijkstra over all pairs the planner's motion validator accepts (the planner's tree vertices are added too, so that
// any state it holds besides the scripted samples is in the graph). The rewiring factor makes the k-nearest graph
// complete, so every edge the test uses is one the planner may use, and no planner edge is outside the test's graph:
// the two costs must agree. A miss means the search dropped an edge that could still improve the solution (a
// rewired vertex's descendants not searched again, pruned subtrees' survivors never queued, ...).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <queue>
#include <random>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ScriptedSampler.h"
#include "TestSupport.h"

using namespace arcnav;
using arcnav::test::Script;
using arcnav::test::ScriptedObjective;
namespace ob = ompl::base;

namespace
{
    struct Box
    {
        double x0, y0, x1, y1;
    };
    // Walls and blocks that make paths bend several times between the corners.
    const std::vector<Box> kBoxes{{0.25, 0.0, 0.3, 0.7},  {0.45, 0.3, 0.5, 1.0}, {0.65, 0.0, 0.7, 0.55},
                                  {0.62, 0.7, 0.9, 0.75}, {0.1, 0.82, 0.3, 0.9}, {0.8, 0.25, 0.95, 0.4}};

    ob::SpaceInformationPtr boxesSpace()
    {
        return test::unitSquare(
            [](double x, double y)
            {
                return std::none_of(kBoxes.begin(), kBoxes.end(),
                                    [x, y](const Box &b) { return x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1; });
            },
            0.002);
    }

    // Dijkstra from the first to the last state over every pair no farther apart than radius that the motion
    // validator accepts.
    double shortestPath(const ob::SpaceInformationPtr &si, const std::vector<ob::State *> &states,
                        double radius = std::numeric_limits<double>::infinity())
    {
        const std::size_t n = states.size();
        std::vector<double> dist(n, std::numeric_limits<double>::infinity());
        std::vector<bool> done(n, false);
        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        dist[0] = 0.0;
        open.emplace(0.0, 0u);
        while (!open.empty())
        {
            const auto [d, u] = open.top();
            open.pop();
            if (done[u])
                continue;
            done[u] = true;
            if (u == n - 1u)
                return d;
            for (std::size_t v = 0u; v < n; ++v)
            {
                if (done[v])
                    continue;
                const double length = si->distance(states[u], states[v]);
                const double via = d + length;
                if (length <= radius && via < dist[v] && si->checkMotion(states[u], states[v]))
                {
                    dist[v] = via;
                    open.emplace(via, v);
                }
            }
        }
        return std::numeric_limits<double>::infinity();
    }
} // namespace

namespace
{
    struct Outcome
    {
        double cost;    // the planner's
        double optimum; // the test's, through the same samples
        std::size_t states;
    };

    // One run on the scripted samples of `seed`, stopped two batches after the script ran dry (those batches add
    // nothing, so they only search), and the shortest path through the samples within `radius` (see the tests).
    Outcome runScripted(unsigned int seed, std::size_t numSamples, bool kNearest, double rewireFactor,
                        bool radiusFromRgg)
    {
        const ob::SpaceInformationPtr si = boxesSpace();
        auto script = std::make_shared<Script>();
        std::mt19937 generator(seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        for (std::size_t i = 0u; i < numSamples; ++i)
            script->samples.push_back({unit(generator), unit(generator)});

        const ob::ProblemDefinitionPtr pdef =
            test::squareProblem(si, {0.05, 0.05}, {0.95, 0.95}, std::make_shared<ScriptedObjective>(si, script));
        const ob::State *start = pdef->getStartState(0u);
        const ob::State *goal = pdef->getGoal()->as<ob::GoalState>()->getState();

        auto planner = std::make_shared<test::Planner>(si);
        planner->setProblemDefinition(pdef);
        planner->setUseKNearest(kNearest);
        planner->setRewireFactor(rewireFactor);
        planner->setSolutionShortcuts(0u); // the graph's own solution: a shortened one may undercut it
        auto dryBatch = std::make_shared<std::size_t>(0u);
        const ob::PlannerStatus status = planner->solve(
            test::either(test::twoBatchesAfterTheScriptRanDry(*planner, script, dryBatch), test::safetyCap(120.0)));
        EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_NE(*dryBatch, 0u) << "stopped by the safety cap";

        std::vector<ob::State *> states{si->cloneState(start)};
        for (const auto &sample : script->handedOut)
        {
            ob::State *state = si->allocState();
            state->as<ob::RealVectorStateSpace::StateType>()->values[0] = sample[0];
            state->as<ob::RealVectorStateSpace::StateType>()->values[1] = sample[1];
            if (si->isValid(state))
                states.push_back(state);
            else
                si->freeState(state);
        }
        // Any state the planner holds besides the samples (goal roots: here the goal, again) is in its trees.
        ob::PlannerData data(si);
        planner->getPlannerData(data);
        for (unsigned int i = 0u; i < data.numVertices(); ++i)
            states.push_back(si->cloneState(data.getVertex(i).getState()));
        states.push_back(si->cloneState(goal));
        double radius = std::numeric_limits<double>::infinity();
        if (radiusFromRgg)
        {
            // BIT*'s r-disc radius in R^2 over the unit square (the measure the scripted sampler reports) for every
            // state above (tree vertices counted twice): no larger than the planner's final radius, which counts
            // only the states it kept after pruning (the radius falls as the number of states grows).
            const double q = static_cast<double>(states.size());
            const double rRgg = 2.0 * std::sqrt(1.5 * (1.0 / M_PI));
            radius = rewireFactor * rRgg * std::sqrt(std::log(q) / q);
        }
        const Outcome outcome{test::solutionCost(pdef), shortestPath(si, states, radius), states.size()};
        for (ob::State *state : states)
            si->freeState(state);
        return outcome;
    }
} // namespace

// The k-nearest graph made complete (k = ceil(20 * e * 1.5 * ln q) exceeds the number of samples): every pair is a
// neighbour, and no planner edge is outside the test's graph, so the two costs are equal.
TEST(BITstar2, SolutionIsTheShortestPathThroughItsOwnSamplesOnceTheyStopComing)
{
    for (unsigned int seed = 1u; seed <= 30u; ++seed)
    {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const Outcome outcome = runScripted(seed, 250u, true, 20.0, false);
        EXPECT_NEAR(outcome.cost, outcome.optimum, 1e-9 * outcome.optimum) << outcome.states << " states";
    }
}

// The r-disc graph: the planner's radius shrinks from batch to batch and it keeps the longer edges of earlier batches,
// so its cost may be lower than the shortest path within the final radius, never higher. Seed 288 (of 1 to 300) is an
// instance where the optimum needs a rewired vertex's descendant to be searched again: a planner that expands only the
// rewired vertex ends at 2.19589 instead of 2.19526.
TEST(BITstar2, SolutionIsNoWorseThanTheShortestPathWithinTheFinalRadius)
{
    for (unsigned int seed = 281u; seed <= 300u; ++seed)
    {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const Outcome outcome = runScripted(seed, 600u, false, 1.1, true);
        ASSERT_TRUE(std::isfinite(outcome.optimum)) << "the test's graph is too sparse to connect";
        EXPECT_LE(outcome.cost, outcome.optimum * (1.0 + 1e-9)) << outcome.states << " states";
    }
}
