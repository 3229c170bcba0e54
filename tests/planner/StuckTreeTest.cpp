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

// A tree that cannot grow through the batch's uniform samples (it sits in a small room) grows by draws near its own
// vertices, never through a wall, and leaves the room through a door that faces away from the goal. A batch that
// brings no valid sample does not make a tree stuck, unless no batch has brought one yet.
#include <string>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "arcnav/problems/OmplDemoProblems.h"
#include "ScriptedSampler.h"
#include "TestSupport.h"

using namespace arcnav;
using arcnav::test::ob::PlannerStatus;
namespace ob = ompl::base;

namespace
{
    constexpr double kCap = 60.0; // seconds, safety only
    constexpr std::size_t kSide = 60u;

    // A kSide x kSide grid with the start in a 2 x 2 room (cells [2, 4) x [28, 30) in map coordinates) and the goal
    // in the open far right. With a door the room opens to the left (away from the goal); without one it is closed.
    std::vector<std::string> roomMap(bool door)
    {
        std::vector<std::string> rows(kSide, std::string(kSide, '.'));
        const std::size_t top = 29u; // map row of the room's upper cells (row 0 is the top)
        for (std::size_t r = top - 1u; r <= top + 2u; ++r)
            for (std::size_t c = 1u; c <= 4u; ++c)
                rows[r][c] = '#';
        for (std::size_t r = top; r <= top + 1u; ++r)
            for (std::size_t c = 2u; c <= 3u; ++c)
                rows[r][c] = '.';
        if (door)
            rows[top][1u] = '.';
        rows[top][2u] = 'S';
        rows[top][kSide - 3u] = 'G';
        return rows;
    }

    // The forward tree's vertices (tag 1 in getPlannerData()).
    std::vector<std::vector<double>> forwardVertices(const problems::Problem &problem, const test::Planner &planner)
    {
        ob::PlannerData data(problem.si());
        planner.getPlannerData(data);
        std::vector<std::vector<double>> vertices;
        for (unsigned int i = 0u; i < data.numVertices(); ++i)
        {
            const ob::PlannerDataVertex &vertex = data.getVertex(i);
            if (vertex.getTag() != 1)
                continue;
            const auto *values = vertex.getState()->as<ob::RealVectorStateSpace::StateType>()->values;
            vertices.push_back({values[0], values[1]});
        }
        return vertices;
    }
} // namespace

TEST(BITstar2StuckTree, GrowsInsideAClosedRoomAndNeverThroughItsWalls)
{
    const problems::Problem problem = problems::makeGridMap(roomMap(false), "closed_room");
    std::size_t grown[2] = {0u, 0u};
    for (const unsigned int draws : {0u, 100u})
    {
        auto planner = test::makePlanner(problem);
        planner->setStuckTreeDrawsPerBatch(draws);
        const PlannerStatus status =
            planner->solve(test::either(test::evaluationLimit(100000u), test::safetyCap(kCap)));
        EXPECT_EQ(PlannerStatus::StatusType(status), PlannerStatus::TIMEOUT) << status.asString();
        ASSERT_GE(planner->numBatches(), 5u);
        const auto vertices = forwardVertices(problem, *planner);
        for (const auto &v : vertices)
        {
            // The room's free cells span x in [2, 4] and y in [29, 31] (grid row 29 of 60 is y in [30, 31)).
            EXPECT_TRUE(v[0] > 2.0 && v[0] < 4.0 && v[1] > 29.0 && v[1] < 31.0)
                << "forward vertex (" << v[0] << ", " << v[1] << ") outside the closed room";
        }
        grown[draws == 0u ? 0 : 1] = vertices.size();
    }
    // Uniform samples seldom land in a room of 4 of 3600 cells; the draws near the tree fill it. Over 40 processes
    // (OMPL's seed differs in each) with OMPL 1.5.2 and 2.0.2: 1-9 vertices without the draws, 72-177 with them.
    EXPECT_GE(grown[1], 50u);
    EXPECT_GT(grown[1], 4u * grown[0]);
}

TEST(BITstar2StuckTree, LeavesASmallRoomThroughADoorFacingAwayFromTheGoal)
{
    const problems::Problem problem = problems::makeGridMap(roomMap(true), "room_with_door");
    auto planner = test::makePlanner(problem);
    for (int query = 0; query < 5; ++query)
    {
        planner->clear();
        problem.pdef()->clearSolutionPaths();
        const PlannerStatus status = planner->solve(
            test::either(test::firstSolutionOrCap(problem.pdef(), kCap), test::evaluationLimit(200000u)));
        ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION)
            << "query " << query << ": " << status.asString();
        auto path = test::solutionPath(problem.pdef());
        ASSERT_NE(path, nullptr);
        EXPECT_TRUE(test::isValidSolution(problem, *path)) << "query " << query;
    }
}

namespace
{
    // The unit square cut by a wall at x in (w, w + 0.2) with an island in it, [w + 0.08, w + 0.12] x [0.48, 0.52],
    // that neither side reaches: the start at (0.2, 0.5) on the left, the goal on the right. The scripted sampler
    // gives out `samples` and then none (checked to be all given out when `allHandedOut`), and the run stops at its
    // 30th batch. Returns the forward tree's vertices and the planner's state checks (the samples' and the draws').
    struct ThirtyBatches
    {
        std::size_t forwardVertices;
        std::size_t stateChecks;
    };
    ThirtyBatches afterThirtyBatches(const std::vector<std::array<double, 2>> &samples, double w = 0.4,
                                     bool allHandedOut = true, unsigned int drawsPerBatch = 100u)
    {
        const ob::SpaceInformationPtr si = test::unitSquare(
            [w](double x, double y)
            {
                const bool island = x >= w + 0.08 && x <= w + 0.12 && y >= 0.48 && y <= 0.52;
                return x <= w || x >= w + 0.2 || island;
            },
            0.005);
        auto script = std::make_shared<test::Script>();
        script->samples = samples;
        const ob::ProblemDefinitionPtr pdef = test::squareProblem(
            si, {0.2, 0.5}, {w + 0.2 + (0.8 - w) / 2.0, 0.5}, std::make_shared<test::ScriptedObjective>(si, script));

        auto planner = std::make_shared<test::Planner>(si);
        planner->setProblemDefinition(pdef);
        planner->setStuckTreeDrawsPerBatch(drawsPerBatch);
        planner->setRootDraws(0u); // the state checks counted here are the stuck trees' draws only
        const ob::PlannerTerminationCondition thirtyBatches(
            [&] { return test::progressDouble(*planner, "batches INTEGER") >= 30.0; });
        const PlannerStatus status = planner->solve(test::either(thirtyBatches, test::safetyCap(kCap)));
        EXPECT_EQ(PlannerStatus::StatusType(status), PlannerStatus::TIMEOUT) << status.asString();
        EXPECT_GE(planner->numBatches(), 30u) << "stopped by the safety cap";
        if (allHandedOut)
        {
            EXPECT_EQ(script->handedOut.size(), samples.size());
        }
        return {static_cast<std::size_t>(test::progressDouble(*planner, "forward vertices INTEGER")),
                static_cast<std::size_t>(test::progressDouble(*planner, "state collision checks INTEGER"))};
    }

    // 10,000 samples on the island of the wall at x in (w, w + 0.2): valid, and out of both trees' reach.
    std::vector<std::array<double, 2>> islandSamples(double w)
    {
        std::vector<std::array<double, 2>> island;
        for (int i = 0; i < 100; ++i)
            for (int j = 0; j < 100; ++j)
                island.push_back({w + 0.0805 + 0.00039 * i, 0.4805 + 0.00039 * j});
        return island;
    }
} // namespace

TEST(BITstar2StuckTree, BatchesWithoutValidSamplesDoNotMakeATreeStuck)
{
    // The first batch brings one valid sample, on the island: neither tree reaches it, so both are stuck and draw
    // once, at the second batch (a probe; its draws may all be refused). The later batches bring nothing, which says
    // nothing about the trees: no more draws (counting every batch as evidence, the trees draw again and again).
    const ThirtyBatches run = afterThirtyBatches({{0.5, 0.5}});
    EXPECT_GT(run.stateChecks, 1u) << "no tree drew";
    EXPECT_LE(run.stateChecks, 1u + 2u * 5u) << "a tree drew in more than one batch";
    EXPECT_LE(run.forwardVertices, 1u + 100u);
}

TEST(BITstar2StuckTree, DrawsWhileNoBatchHasBroughtAValidSample)
{
    // No batch brings a valid sample (the script is empty): the draws are the only source of states and go on at
    // every batch.
    EXPECT_GT(afterThirtyBatches({}).forwardVertices, 1u + 100u);
}

TEST(BITstar2StuckTree, ATreeWithFreeSpaceAroundItDrawsOnlyProbes)
{
    // The wall at x in (0.75, 0.95). Every batch brings valid samples, all on the island, which neither tree reaches:
    // both trees are stuck at every batch. But the forward tree stands in the open left part, where most draws are
    // kept: it draws a probe of 5 at batches 2, 4, 8 and 16, not 100 at each batch (drawing 100 at every batch, it
    // holds about 2,700 vertices). A probe of 5 keeps two or fewer about once in a hundred runs; the tree then draws
    // one full round, which shows the open space again.
    constexpr double w = 0.75;
    const std::size_t vertices = afterThirtyBatches(islandSamples(w), w, false).forwardVertices;
    EXPECT_GT(vertices, 1u) << "the forward tree never drew";
    EXPECT_LE(vertices, 1u + 4u * 5u + 100u) << "the forward tree drew more than four probes and one full round";
}

TEST(BITstar2StuckTree, ARoundStopsOnceItShowsThatMostOfItsDrawsAreKept)
{
    // The world of the test above with 2,000 draws per batch, so that a probe is 100 draws. In the open left part
    // nearly every draw is kept, and each round stops after 5 or a few more: the forward tree, stuck at every batch,
    // gains a few vertices per probe (drawing each probe whole, about 100: some 400 after four probes).
    constexpr double w = 0.75;
    const std::size_t vertices = afterThirtyBatches(islandSamples(w), w, false, 2000u).forwardVertices;
    EXPECT_GT(vertices, 1u) << "the forward tree never drew";
    EXPECT_LE(vertices, 1u + 4u * 20u) << "the forward tree's rounds went on after most of their draws were kept";
}

TEST(BITstar2StuckTree, WhileNoBatchHasBroughtAValidSampleATreeRunsAlongAThinCorridor)
{
    // OMPL's hypercube corridor in R^6 (width 0.1 along six edges of the unit hypercube) with no uniform sample at
    // all (the script is empty): the draws are all the trees grow by. Drawn near the vertex nearest to a uniform
    // state, they extend the trees' frontiers and meet within some 50,000 state checks (four seeds: 33,000-49,000);
    // drawn near random vertices, the trees fill their corners and have not met after 2,000,000.
    problems::Problem problem = problems::makeHypercubeCorridor(6u, 0.1);
    auto script = std::make_shared<test::Script>();
    const ob::ProblemDefinitionPtr pdef = problem.setup->getProblemDefinition();
    pdef->setOptimizationObjective(std::make_shared<test::ScriptedObjective>(problem.si(), script));
    auto planner = std::make_shared<test::Planner>(problem.si());
    planner->setProblemDefinition(pdef);
    const ob::PlannerTerminationCondition checks(
        [&] { return test::progressDouble(*planner, "state collision checks INTEGER") >= 500000.0; });
    const PlannerStatus status = planner->solve(
        test::either(test::either(checks, ob::exactSolnPlannerTerminationCondition(pdef)), test::safetyCap(kCap)));
    EXPECT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();
    EXPECT_TRUE(script->handedOut.empty());
}
